// The packet tracer's kernels on 8 AVX2 lanes (packet_tracer_lanes.inc), chosen at run time
// when the CPU has AVX2; the build itself targets baseline x86-64. Only the kernels are
// compiled for AVX2: everything they call from other files is out of line, and no library
// header is included inside the target region.
#include <cstdint>
#include <cstring>

#include "sim/eye/packet_tracer_constants.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

#pragma GCC push_options
#pragma GCC target("avx2")
#define PURKINJE_PACKET_NS packet_avx2
#define PURKINJE_PACKET_LANES 8
#define PURKINJE_PACKET_AVX2 1
#define PURKINJE_PACKET_AVX512 0
#include "sim/eye/packet_tracer_lanes.inc"
#pragma GCC pop_options

namespace purkinje::sim::packet_avx2 {
bool Available() { return __builtin_cpu_supports("avx2"); }
}  // namespace purkinje::sim::packet_avx2

#else

namespace purkinje::sim::packet_avx2 {
bool Available() { return false; }
void Trace(const packet_internal::PacketConstants&, const float*, const float*, float*, uint8_t*) {}
unsigned MissesEyeRegion(const packet_internal::PacketConstants&, const float*, const float*) {
  return 0;
}
void FaceRadiance(const packet_internal::PacketConstants&, const float*, const float*, float*) {}
}  // namespace purkinje::sim::packet_avx2

#endif
