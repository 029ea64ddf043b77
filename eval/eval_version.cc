// Anchor translation unit so the eval library exists before its components land.
namespace purkinje::eval {
const char* EvalComponentName() { return "eval"; }
}  // namespace purkinje::eval
