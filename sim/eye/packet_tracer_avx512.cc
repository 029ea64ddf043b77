// The packet tracer's kernels on 16 AVX-512 lanes (packet_tracer_lanes.inc), chosen at run time
// when the CPU has AVX-512 F and DQ; the build itself targets baseline x86-64. As for AVX2
// (packet_tracer_avx2.cc), only the kernels are compiled for the wider instruction set.
// AVX-512 implies FMA, so contraction of a * b + c into one rounding is switched off here:
// the kernels must give the bits of the SSE and AVX2 ones.
#include <cstdint>
#include <cstring>

#include "sim/eye/packet_tracer_constants.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq")
#pragma GCC optimize("fp-contract=off")
#define PURKINJE_PACKET_NS packet_avx512
#define PURKINJE_PACKET_LANES 16
#define PURKINJE_PACKET_AVX2 0
#define PURKINJE_PACKET_AVX512 1
#include "sim/eye/packet_tracer_lanes.inc"
#pragma GCC pop_options

namespace purkinje::sim::packet_avx512 {
bool Available() { return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq"); }
}  // namespace purkinje::sim::packet_avx512

#else

namespace purkinje::sim::packet_avx512 {
bool Available() { return false; }
void Trace(const packet_internal::PacketConstants&, const float*, const float*, float*, uint8_t*) {}
unsigned MissesEyeRegion(const packet_internal::PacketConstants&, const float*, const float*) {
  return 0;
}
void FaceRadiance(const packet_internal::PacketConstants&, const float*, const float*, float*) {}
}  // namespace purkinje::sim::packet_avx512

#endif
