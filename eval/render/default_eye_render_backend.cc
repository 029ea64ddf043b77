// Kept apart from render_job.cc so that code using RunRenderJob with its own backend (tests)
// does not need the ray tracer linked.
#include "eval/render/render_job.h"

namespace purkinje::eval {

EyeRenderBackend DefaultEyeRenderBackend() {
  EyeRenderBackend b;
  b.render = &sim::RenderEye;
  b.truth_to_json = [](const sim::EyeTruth& t) { return sim::ToJson(t); };
  return b;
}

}  // namespace purkinje::eval
