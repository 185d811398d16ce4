// Labels with stb_truetype and a system TrueType font (DejaVu Sans from fonts-dejavu-core).
// Glyphs are rasterised at the output resolution and blended onto the image after the GL pass,
// so text is sharp and never supersampled.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "render/draw_list.hpp"
#include "render/image.hpp"

struct stbtt_fontinfo;

namespace swarmbox::render {

/// Where find_font() looks when neither RenderOptions::font_path nor $SWARMBOX_FONT is set.
const std::vector<std::string>& standard_font_paths();

/// The font to use: `explicit_path` if given (it must exist), else $SWARMBOX_FONT, else the
/// first standard path that exists. Throws RenderError listing what was tried.
std::string find_font(const std::string& explicit_path);

class Font : public TextMeasure {
 public:
  /// Reads and parses a .ttf; throws RenderError if it cannot.
  explicit Font(const std::string& path);
  ~Font() override;
  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;

  double width_px(std::string_view utf8, double size_px) const override;
  /// Blends the label onto the image.
  void draw(Image& image, const Label& label) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<unsigned char> data_;
  std::unique_ptr<stbtt_fontinfo> info_;
};

}  // namespace swarmbox::render
