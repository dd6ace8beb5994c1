#include "gw/eval/confidence.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace gw::eval {

namespace {

// What the means need from a set of frames: sums and counts, so that a resample adds scenes.
struct Sums {
  int frames = 0;
  std::array<double, 6> l2{}, col{};
  std::array<bool, 6> covered{};
  double pdms = 0, epdms = 0;
  int pdms_n = 0, epdms_n = 0;

  void add(const FrameResult& r) {
    if (r.scores) {
      ++frames;
      for (std::size_t h = 0; h < 6; ++h) {
        if (!std::isfinite(r.scores->l2[h])) continue;
        covered[h] = true;
        l2[h] += r.scores->l2[h];
        col[h] += r.scores->collision[h];
      }
    }
    if (r.driving && r.driving->pdms) pdms += *r.driving->pdms, ++pdms_n;
    if (r.driving && r.driving->epdms) epdms += *r.driving->epdms, ++epdms_n;
  }
  void add(const Sums& o) {
    frames += o.frames;
    for (std::size_t h = 0; h < 6; ++h) {
      l2[h] += o.l2[h];
      col[h] += o.col[h];
      covered[h] = covered[h] || o.covered[h];
    }
    pdms += o.pdms, pdms_n += o.pdms_n;
    epdms += o.epdms, epdms_n += o.epdms_n;
  }
  // As summarise(): over the scored frames; an average over the horizons is NaN when one is.
  MeanColumns means() const {
    MeanColumns m{};
    m[kL2Avg] = m[kCollisionAvg] = 0;
    for (std::size_t h = 0; h < 6; ++h) {
      const bool some = frames > 0 && covered[h];
      m[h] = some ? l2[h] / frames : std::nan("");
      m[kCollisionFirst + h] = some ? 100.0 * col[h] / frames : std::nan("");
      m[kL2Avg] += m[h] / 6;
      m[kCollisionAvg] += m[kCollisionFirst + h] / 6;
    }
    m[kPdms] = pdms_n ? pdms / pdms_n : std::nan("");
    m[kEpdms] = epdms_n ? epdms / epdms_n : std::nan("");
    return m;
  }
};

// SplitMix64: small, fast and the same on every platform (std::uniform_int_distribution is not).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
};

// The percentile intervals of `statistic` over resamples of `scenes` indices.
template <class Statistic>
MeanIntervals bootstrap(std::size_t scenes, const Bootstrap& b, Statistic&& statistic) {
  MeanIntervals out;
  for (Interval& i : out) i = {std::nan(""), std::nan("")};
  if (scenes < 2 || b.resamples < 1) return out;
  SplitMix64 rng{b.seed};
  std::array<std::vector<double>, kMeanColumns> draws;
  std::vector<std::size_t> pick(scenes);
  for (int r = 0; r < b.resamples; ++r) {
    for (std::size_t& p : pick) p = static_cast<std::size_t>(rng.next() % scenes);
    const MeanColumns m = statistic(pick);
    for (int c = 0; c < kMeanColumns; ++c) {
      if (std::isfinite(m[static_cast<std::size_t>(c)]))
        draws[static_cast<std::size_t>(c)].push_back(m[static_cast<std::size_t>(c)]);
    }
  }
  const double tail = (1 - b.level) / 2;
  for (int c = 0; c < kMeanColumns; ++c) {
    auto& d = draws[static_cast<std::size_t>(c)];
    // A mean undefined in some resamples (a horizon only some scenes reach) has no interval.
    if (d.size() != static_cast<std::size_t>(b.resamples)) continue;
    std::sort(d.begin(), d.end());
    out[static_cast<std::size_t>(c)] = {quantile_of_sorted(d, tail),
                                        quantile_of_sorted(d, 1 - tail)};
  }
  return out;
}

}  // namespace

bool Interval::defined() const {
  return std::isfinite(lo) && std::isfinite(hi);
}

std::string mean_column_name(int c) {
  if (c < 6) return "l2_" + std::to_string(c + 1) + "s";
  if (c == kL2Avg) return "l2_avg";
  if (c < kCollisionAvg) return "col_" + std::to_string(c - kCollisionFirst + 1) + "s";
  if (c == kCollisionAvg) return "col_avg";
  return c == kPdms ? "pdms" : "epdms";
}

double quantile_of_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::nan("");
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(pos));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (pos - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

MeanIntervals mean_intervals(const std::vector<FrameResult>& results, const Bootstrap& b) {
  std::map<std::string, std::size_t> index;
  std::vector<Sums> per_scene;
  for (const FrameResult& r : results) {
    const auto [it, added] = index.emplace(r.scene, per_scene.size());
    if (added) per_scene.emplace_back();
    per_scene[it->second].add(r);
  }
  return bootstrap(per_scene.size(), b, [&](const std::vector<std::size_t>& pick) {
    Sums total;
    for (const std::size_t s : pick) total.add(per_scene[s]);
    return total.means();
  });
}

PairedDifference paired_difference(const std::vector<FrameResult>& row,
                                   const std::vector<FrameResult>& base, const Bootstrap& b) {
  std::map<std::pair<std::string, std::size_t>, const FrameResult*> base_frames;
  for (const FrameResult& r : base) {
    if (r.scores) base_frames[{r.scene, r.frame}] = &r;
  }
  std::map<std::string, std::size_t> index;
  std::vector<std::pair<Sums, Sums>> per_scene;  // (row, base) over the matched frames
  PairedDifference out;
  for (const FrameResult& r : row) {
    if (!r.scores) continue;
    const auto match = base_frames.find({r.scene, r.frame});
    if (match == base_frames.end()) continue;
    const auto [it, added] = index.emplace(r.scene, per_scene.size());
    if (added) per_scene.emplace_back();
    per_scene[it->second].first.add(r);
    per_scene[it->second].second.add(*match->second);
    ++out.frames;
  }
  out.scenes = static_cast<int>(per_scene.size());
  const auto difference = [&](const std::vector<std::size_t>& pick) {
    Sums a, c;
    for (const std::size_t s : pick) {
      a.add(per_scene[s].first);
      c.add(per_scene[s].second);
    }
    const MeanColumns x = a.means(), y = c.means();
    MeanColumns d{};
    for (std::size_t k = 0; k < d.size(); ++k) d[k] = x[k] - y[k];
    return d;
  };
  std::vector<std::size_t> all(per_scene.size());
  for (std::size_t s = 0; s < all.size(); ++s) all[s] = s;
  out.difference = difference(all);
  out.interval = bootstrap(per_scene.size(), b, difference);
  return out;
}

}  // namespace gw::eval
