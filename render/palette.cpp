#include "render/palette.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace swarmbox::render {

namespace {

std::uint32_t key(Colour c) {
  return (static_cast<std::uint32_t>(c.r) << 16) | (static_cast<std::uint32_t>(c.g) << 8) | c.b;
}

Colour colour_of(std::uint32_t k) {
  return {static_cast<std::uint8_t>(k >> 16), static_cast<std::uint8_t>(k >> 8),
          static_cast<std::uint8_t>(k)};
}

std::uint8_t channel(Colour c, int axis) {
  return axis == 0 ? c.r : axis == 1 ? c.g : c.b;
}

struct Entry {
  Colour colour;
  std::uint64_t count;
};

/// A box of the median cut: a range of `entries`.
struct CutBox {
  std::size_t begin, end;
  std::uint64_t weight;
  int axis;    ///< the channel with the widest range
  int spread;  ///< that range
};

CutBox make_box(std::vector<Entry>& entries, std::size_t begin, std::size_t end) {
  CutBox box{begin, end, 0, 0, -1};
  int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
  for (std::size_t k = begin; k < end; ++k) {
    box.weight += entries[k].count;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min<int>(lo[a], channel(entries[k].colour, a));
      hi[a] = std::max<int>(hi[a], channel(entries[k].colour, a));
    }
  }
  for (int a = 0; a < 3; ++a)
    if (hi[a] - lo[a] > box.spread) box.spread = hi[a] - lo[a], box.axis = a;
  return box;
}

Colour mean_colour(const std::vector<Entry>& entries, const CutBox& box) {
  double sum[3] = {0, 0, 0};
  for (std::size_t k = box.begin; k < box.end; ++k)
    for (int a = 0; a < 3; ++a)
      sum[a] += static_cast<double>(channel(entries[k].colour, a)) * entries[k].count;
  const double w = std::max<double>(1.0, static_cast<double>(box.weight));
  return {static_cast<std::uint8_t>(sum[0] / w + 0.5), static_cast<std::uint8_t>(sum[1] / w + 0.5),
          static_cast<std::uint8_t>(sum[2] / w + 0.5)};
}

}  // namespace

Palette Palette::for_images(std::span<const Image> samples, int size) {
  size = std::clamp(size, 2, kMaxColours);
  std::unordered_map<std::uint32_t, std::uint64_t> histogram;
  std::uint64_t pixels = 0;
  for (const Image& image : samples)
    for (std::size_t k = 0; k + 2 < image.rgb.size(); k += 3) {
      ++histogram[key({image.rgb[k], image.rgb[k + 1], image.rgb[k + 2]})];
      ++pixels;
    }
  std::vector<Entry> entries;
  entries.reserve(histogram.size());
  for (const auto& [k, count] : histogram) entries.push_back({colour_of(k), count});
  // Deterministic order whatever the hash map did: by count, then by colour.
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.count != b.count ? a.count > b.count : key(a.colour) < key(b.colour);
  });
  std::vector<Colour> colours;
  if (static_cast<int>(entries.size()) <= size) {
    for (const Entry& e : entries) colours.push_back(e.colour);
    if (colours.empty()) colours.push_back(palette::kBackground);
    return Palette(std::move(colours));
  }
  // Colours covering at least 0.2 % of the pixels (flat fills, text, robot colours) are kept
  // exactly, up to half of the table; median cut shares the rest among the remaining entries.
  const std::size_t exact_limit = static_cast<std::size_t>(size) / 2;
  std::size_t exact = 0;
  while (exact < entries.size() && exact < exact_limit && entries[exact].count * 500 >= pixels)
    colours.push_back(entries[exact++].colour);
  std::vector<Entry> rest(entries.begin() + static_cast<std::ptrdiff_t>(exact), entries.end());
  const std::size_t boxes_wanted = static_cast<std::size_t>(size) - colours.size();
  std::vector<CutBox> boxes{make_box(rest, 0, rest.size())};
  while (boxes.size() < boxes_wanted) {
    // Split the heaviest box that can still be split, at its weighted median.
    std::size_t pick = boxes.size();
    for (std::size_t b = 0; b < boxes.size(); ++b)
      if (boxes[b].spread > 0 && boxes[b].end - boxes[b].begin > 1 &&
          (pick == boxes.size() ||
           boxes[b].weight * static_cast<std::uint64_t>(boxes[b].spread) >
               boxes[pick].weight * static_cast<std::uint64_t>(boxes[pick].spread)))
        pick = b;
    if (pick == boxes.size()) break;
    const CutBox box = boxes[pick];
    const int axis = box.axis;
    std::sort(rest.begin() + static_cast<std::ptrdiff_t>(box.begin),
              rest.begin() + static_cast<std::ptrdiff_t>(box.end),
              [axis](const Entry& a, const Entry& b) {
                const int ca = channel(a.colour, axis), cb = channel(b.colour, axis);
                return ca != cb ? ca < cb : key(a.colour) < key(b.colour);
              });
    std::uint64_t acc = 0;
    std::size_t split = box.begin + 1;
    for (std::size_t k = box.begin; k < box.end - 1; ++k) {
      acc += rest[k].count;
      split = k + 1;
      if (2 * acc >= box.weight) break;
    }
    boxes[pick] = make_box(rest, box.begin, split);
    boxes.push_back(make_box(rest, split, box.end));
  }
  for (const CutBox& box : boxes) colours.push_back(mean_colour(rest, box));
  return Palette(std::move(colours));
}

Palette::Palette(std::vector<Colour> colours) : colours_(std::move(colours)) {
  if (colours_.empty() || colours_.size() > static_cast<std::size_t>(kMaxColours))
    throw std::invalid_argument("Palette: needs 1 to 255 colours");
}

std::uint8_t Palette::nearest(Colour c) const {
  int best = 0;
  long best_d = std::numeric_limits<long>::max();
  for (std::size_t k = 0; k < colours_.size(); ++k) {
    const long dr = c.r - colours_[k].r, dg = c.g - colours_[k].g, db = c.b - colours_[k].b;
    const long d = dr * dr + dg * dg + db * db;
    if (d < best_d) best_d = d, best = static_cast<int>(k);
  }
  return static_cast<std::uint8_t>(best);
}

std::uint8_t Palette::index_of(Colour c) {
  if (cache_.empty()) cache_.assign(std::size_t{1} << 24, 0);
  std::uint8_t& slot = cache_[key(c)];
  if (slot == 0) slot = static_cast<std::uint8_t>(nearest(c) + 1);
  return static_cast<std::uint8_t>(slot - 1);
}

void Palette::map(const Image& image, std::vector<std::uint8_t>& out) {
  out.resize(static_cast<std::size_t>(image.width) * image.height);
  for (std::size_t p = 0; p < out.size(); ++p)
    out[p] = index_of({image.rgb[3 * p], image.rgb[3 * p + 1], image.rgb[3 * p + 2]});
}

}  // namespace swarmbox::render
