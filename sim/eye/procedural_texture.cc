#include "sim/eye/procedural_texture.h"

#include <cmath>
#include <stdexcept>

namespace purkinje::sim {
namespace {

// Periodic value noise: lattice of `cells` x `cells` random values, smooth-step interpolated.
class PeriodicNoise {
 public:
  PeriodicNoise(uint64_t seed, int cells_x, int cells_y) : nx_(cells_x), ny_(cells_y) {
    lattice_.resize(static_cast<size_t>(nx_) * ny_);
    uint64_t h = seed;
    for (auto& l : lattice_) {
      h = SplitMix64(h);
      l = 2 * HashToUnit(h) - 1;
    }
  }
  // x in [0, cells_x), y in [0, cells_y) (wrapped).
  double operator()(double x, double y) const {
    const double fx = std::floor(x), fy = std::floor(y);
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    double tx = x - fx, ty = y - fy;
    tx = tx * tx * (3 - 2 * tx);
    ty = ty * ty * (3 - 2 * ty);
    auto at = [&](int i, int j) {
      i = ((i % nx_) + nx_) % nx_;
      j = ((j % ny_) + ny_) % ny_;
      return lattice_[j * nx_ + i];
    };
    const double a = at(ix, iy), b = at(ix + 1, iy), c = at(ix, iy + 1), d = at(ix + 1, iy + 1);
    return (1 - ty) * ((1 - tx) * a + tx * b) + ty * ((1 - tx) * c + tx * d);
  }

 private:
  int nx_, ny_;
  std::vector<double> lattice_;
};

TileTexture MakeTile(uint64_t seed, int size, int base_cells, int octaves) {
  TileTexture t;
  t.size = size;
  t.v.assign(static_cast<size_t>(size) * size, 0.f);
  double amp = 1, norm = 0;
  for (int o = 0; o < octaves; ++o) {
    const int cells = base_cells << o;
    PeriodicNoise n(SplitMix64(seed + 7919 * o), cells, cells);
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i)
        t.v[j * size + i] +=
            static_cast<float>(amp * n(i * double(cells) / size, j * double(cells) / size));
    norm += amp;
    amp *= 0.5;
  }
  for (auto& x : t.v) x = static_cast<float>(x / norm);
  return t;
}

IrisTexture MakeIris(uint64_t seed) {
  IrisTexture t;
  t.n_rho = 64;
  t.n_theta = 1024;
  t.v.resize(static_cast<size_t>(t.n_rho) * t.n_theta);
  // Radial fibres: noise with many cells around and few along rho, so streaks run radially.
  PeriodicNoise fibres(SplitMix64(seed ^ 0x1111), 160, 6);
  PeriodicNoise fibres2(SplitMix64(seed ^ 0x2222), 400, 10);
  PeriodicNoise crypts(SplitMix64(seed ^ 0x3333), 36, 8);
  PeriodicNoise collar(SplitMix64(seed ^ 0x4444), 24, 1);
  for (int r = 0; r < t.n_rho; ++r) {
    const double rho = (r + 0.5) / t.n_rho;
    for (int a = 0; a < t.n_theta; ++a) {
      const double s = double(a) / t.n_theta;
      // A slow angular wiggle makes the fibres wavy rather than straight spokes.
      const double wig = 0.6 * collar(s * 24, 0.5);
      double v = 1.0 + 0.10 * fibres(s * 160 + 2 * wig, rho * 6) +
                 0.06 * fibres2(s * 400 + 3 * wig, rho * 10);
      // Crypts: darker patches in the mid iris.
      const double c = crypts(s * 36, rho * 8);
      if (c > 0.45 && rho > 0.2 && rho < 0.8) v -= 0.25 * (c - 0.45) / 0.55;
      // Collarette: a brighter, wavy ring about a third of the way out.
      const double rc = 0.33 + 0.05 * collar(s * 24, 0.2);
      v += 0.10 * std::exp(-std::pow((rho - rc) / 0.05, 2));
      // Pupillary ruff (dark rim) and limbal ring (iris root darker).
      v *= 1 - 0.35 * std::exp(-rho / 0.04);
      v *= 1 - 0.45 * std::pow(std::max(0.0, (rho - 0.82) / 0.18), 2);
      t.v[r * t.n_theta + a] = static_cast<float>(v);
    }
  }
  return t;
}

}  // namespace

PaddedTile PadTile(const TileTexture& t) {
  PaddedTile p;
  p.size = t.size;
  const int n = t.size, stride = p.stride();
  p.v.resize(static_cast<size_t>(stride) * stride);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      p.v[static_cast<size_t>(j) * stride + i] = t.v[static_cast<size_t>(j % n) * n + i % n];
  return p;
}

PaddedTile CombineTiles(const TileTexture& coarse, float w_coarse, const TileTexture& fine,
                        float w_fine) {
  const int n = 2 * coarse.size;
  if (fine.size <= 0 || n % fine.size != 0)
    throw std::invalid_argument("CombineTiles: fine.size must divide 2 * coarse.size");
  TileTexture sum;
  sum.size = n;
  sum.v.resize(static_cast<size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      sum.v[static_cast<size_t>(j) * n + i] =
          w_coarse * coarse.Sample(0.5 * i, 0.5 * j) +
          w_fine * fine.v[static_cast<size_t>(j % fine.size) * fine.size + i % fine.size];
  return PadTile(sum);
}

std::shared_ptr<const EyeTextures> GetEyeTextures(uint64_t seed) {
  thread_local std::vector<std::pair<uint64_t, std::shared_ptr<const EyeTextures>>> cache;
  for (const auto& [s, t] : cache)
    if (s == seed) return t;
  auto t = std::make_shared<EyeTextures>();
  t->skin = MakeTile(SplitMix64(seed ^ 0xA5A5), 256, 4, 4);
  t->detail = MakeTile(SplitMix64(seed ^ 0x5A5A), 256, 64, 2);
  t->iris = MakeIris(seed);
  t->face_skin = CombineTiles(t->skin, static_cast<float>(kFaceSkinWeight), t->detail,
                              static_cast<float>(kSkinDetailWeight));
  t->lid_skin = CombineTiles(t->skin, static_cast<float>(kLidSkinWeight), t->detail,
                             static_cast<float>(kSkinDetailWeight));
  t->detail_padded = PadTile(t->detail);
  {
    const int nr = t->iris.n_rho, nt = t->iris.n_theta;
    t->iris_padded.resize(static_cast<size_t>(nr) * (nt + 1));
    for (int r = 0; r < nr; ++r)
      for (int a = 0; a <= nt; ++a)
        t->iris_padded[static_cast<size_t>(r) * (nt + 1) + a] =
            t->iris.v[static_cast<size_t>(r) * nt + a % nt];
  }
  if (cache.size() >= 4) cache.erase(cache.begin());
  cache.emplace_back(seed, t);
  return t;
}

}  // namespace purkinje::sim
