#include "render/font.hpp"

#include <stb_truetype.h>  // implementation lives in Debian's libstb.so

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "render/render_error.hpp"

namespace swarmbox::render {

namespace {

std::vector<char32_t> decode_utf8(std::string_view text) {
  std::vector<char32_t> out;
  for (std::size_t k = 0; k < text.size();) {
    const auto c = static_cast<unsigned char>(text[k]);
    int extra = c < 0x80           ? 0
                : (c >> 5) == 0x6  ? 1
                : (c >> 4) == 0xE  ? 2
                : (c >> 3) == 0x1E ? 3
                                   : -1;
    if (extra < 0 || (extra > 0 && k + static_cast<std::size_t>(extra) >= text.size())) {
      out.push_back(U'?');
      ++k;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    for (int j = 1; j <= extra; ++j)
      cp = (cp << 6) | (static_cast<unsigned char>(text[k + j]) & 0x3F);
    out.push_back(cp);
    k += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

// Heights relative to the em size, for DejaVu Sans-like fonts: where "top" and "middle" put the
// baseline so that digits and capitals look centred.
constexpr double kCapHeight = 0.73;

}  // namespace

const std::vector<std::string>& standard_font_paths() {
  static const std::vector<std::string> paths{
      "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",  // Debian, Ubuntu
      "/usr/share/fonts/dejavu/DejaVuSans.ttf",           // Fedora, RHEL
      "/usr/share/fonts/TTF/DejaVuSans.ttf",              // Arch
      "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
      "/usr/local/share/fonts/DejaVuSans.ttf",
      "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
  };
  return paths;
}

std::string find_font(const std::string& explicit_path) {
  namespace fs = std::filesystem;
  if (!explicit_path.empty()) {
    if (!fs::is_regular_file(explicit_path))
      throw RenderError("render: font file " + explicit_path + " does not exist");
    return explicit_path;
  }
  if (const char* env = std::getenv("SWARMBOX_FONT"); env != nullptr && *env != '\0') {
    if (!fs::is_regular_file(env))
      throw RenderError(std::string("render: $SWARMBOX_FONT=") + env + " does not exist");
    return env;
  }
  std::string tried;
  for (const std::string& path : standard_font_paths()) {
    if (fs::is_regular_file(path)) return path;
    tried += (tried.empty() ? "" : ", ") + path;
  }
  throw RenderError("render: no TrueType font found (tried " + tried +
                    "); install one with `apt-get install fonts-dejavu-core` or set "
                    "SWARMBOX_FONT=/path/to/font.ttf");
}

Font::Font(const std::string& path) : path_(path), info_(std::make_unique<stbtt_fontinfo>()) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RenderError("render: cannot read font file " + path);
  data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  const int offset = stbtt_GetFontOffsetForIndex(data_.data(), 0);
  if (offset < 0 || !stbtt_InitFont(info_.get(), data_.data(), offset))
    throw RenderError("render: " + path + " is not a TrueType font stb_truetype can read");
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

double Font::width_px(std::string_view utf8, double size_px) const {
  const float scale = stbtt_ScaleForMappingEmToPixels(info_.get(), static_cast<float>(size_px));
  const std::vector<char32_t> cps = decode_utf8(utf8);
  double width = 0.0;
  for (std::size_t k = 0; k < cps.size(); ++k) {
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(info_.get(), static_cast<int>(cps[k]), &advance, &lsb);
    width += advance * scale;
    if (k + 1 < cps.size())
      width += scale * stbtt_GetCodepointKernAdvance(info_.get(), static_cast<int>(cps[k]),
                                                     static_cast<int>(cps[k + 1]));
  }
  return width;
}

void Font::draw(Image& image, const Label& label) const {
  if (label.text.empty()) return;
  const stbtt_fontinfo* info = info_.get();
  const float scale = stbtt_ScaleForMappingEmToPixels(info, static_cast<float>(label.size_px));
  int ascent_units = 0, descent_units = 0, gap_units = 0;
  stbtt_GetFontVMetrics(info, &ascent_units, &descent_units, &gap_units);
  const double ascent = ascent_units * scale, descent = -descent_units * scale;

  // Rasterise the line into a coverage bitmap with the baseline at row `baseline`.
  const std::vector<char32_t> cps = decode_utf8(label.text);
  const double text_width = width_px(label.text, label.size_px);
  const int pad = 2;
  const int bw = static_cast<int>(std::ceil(text_width)) + 2 * pad;
  const int baseline = static_cast<int>(std::ceil(ascent)) + pad;
  const int bh = baseline + static_cast<int>(std::ceil(descent)) + pad;
  std::vector<unsigned char> coverage(static_cast<std::size_t>(bw) * bh, 0);
  std::vector<unsigned char> glyph;
  double pen = pad;
  for (std::size_t k = 0; k < cps.size(); ++k) {
    const int cp = static_cast<int>(cps[k]);
    const float shift = static_cast<float>(pen - std::floor(pen));
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBitmapBoxSubpixel(info, cp, scale, scale, shift, 0, &x0, &y0, &x1, &y1);
    const int gw = x1 - x0, gh = y1 - y0;
    if (gw > 0 && gh > 0) {
      glyph.assign(static_cast<std::size_t>(gw) * gh, 0);
      stbtt_MakeCodepointBitmapSubpixel(info, glyph.data(), gw, gh, gw, scale, scale, shift, 0, cp);
      const int ox = static_cast<int>(std::floor(pen)) + x0, oy = baseline + y0;
      for (int y = 0; y < gh; ++y)
        for (int x = 0; x < gw; ++x) {
          const int cx = ox + x, cy = oy + y;
          if (cx < 0 || cy < 0 || cx >= bw || cy >= bh) continue;
          unsigned char& c = coverage[static_cast<std::size_t>(cy) * bw + cx];
          c = std::max(c, glyph[static_cast<std::size_t>(y) * gw + x]);
        }
    }
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(info, cp, &advance, &lsb);
    pen += advance * scale;
    if (k + 1 < cps.size())
      pen += scale * stbtt_GetCodepointKernAdvance(info, cp, static_cast<int>(cps[k + 1]));
  }

  // Where the bitmap's baseline-left corner goes, in the text's own (unrotated) frame.
  double along = 0.0;  // offset of the text start from the anchor, along the text
  if (label.h_align == HAlign::centre) along = -0.5 * text_width;
  if (label.h_align == HAlign::right) along = -text_width;
  double baseline_below_anchor = 0.0;  // baseline offset from the anchor, across the text
  switch (label.v_align) {
    case VAlign::top:
      baseline_below_anchor = kCapHeight * label.size_px;
      break;
    case VAlign::middle:
      baseline_below_anchor = 0.5 * kCapHeight * label.size_px;
      break;
    case VAlign::baseline:
      break;
    case VAlign::bottom:
      baseline_below_anchor = -descent;
      break;
  }

  if (!label.vertical) {
    const int left = static_cast<int>(std::lround(label.at.x + along)) - pad;
    const int top = static_cast<int>(std::lround(label.at.y + baseline_below_anchor)) - baseline;
    for (int y = 0; y < bh; ++y)
      for (int x = 0; x < bw; ++x)
        image.blend(left + x, top + y, label.colour,
                    coverage[static_cast<std::size_t>(y) * bw + x]);
    return;
  }
  // Vertical: a quarter turn counter-clockwise, reading bottom to top, centred on at.y with the
  // capitals' tops at at.x (the aligns do not apply).
  const double baseline_x = label.at.x + kCapHeight * label.size_px;
  const double start_y = label.at.y + 0.5 * text_width;
  const int bx = static_cast<int>(std::lround(baseline_x));
  const int sy = static_cast<int>(std::lround(start_y));
  for (int y = 0; y < bh; ++y)
    for (int x = 0; x < bw; ++x) {
      // Source (x, y): x along the text, y down the glyphs. Rotated: along -> up, down -> right.
      image.blend(bx + (y - baseline), sy - (x - pad), label.colour,
                  coverage[static_cast<std::size_t>(y) * bw + x]);
    }
}

}  // namespace swarmbox::render
