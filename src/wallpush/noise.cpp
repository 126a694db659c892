// wallpush/noise.cpp: the block draw of NormalStream (noise.hpp). Cloned for the baseline, AVX2
// and AVX-512 instruction sets and chosen at load time (GCC target_clones), so the Box-Muller
// transform runs on the widest vectors the CPU has; without contraction to FMA every clone
// computes the same bits (test NoiseStream.BlockDrawEqualsTheScalarFormulas).
#include "wallpush/noise.hpp"

namespace wallpush {

#if defined(__x86_64__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
__attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#endif
void NormalStream::refill() {
  alignas(64) double u[4][kSteps];
  for (int i = 0; i < kSteps; ++i)
    for (int a = 0; a < 4; ++a) u[a][i] = unit_uniform(eng_.next());
  for (int i = 0; i < kSteps; ++i) box_muller(u[0][i], u[1][i], buf_[0][i], buf_[1][i]);
  for (int i = 0; i < kSteps; ++i) box_muller(u[2][i], u[3][i], buf_[2][i], buf_[3][i]);
  pos_ = 0;
}

}  // namespace wallpush
