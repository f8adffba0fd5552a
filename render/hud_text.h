// Screen-space text and panels for the HUD and the rail's distance labels. Glyphs are rasterized
// once by FreeType from a TrueType font (DejaVu Sans from Debian's fonts-dejavu-core) into a
// single-channel atlas texture and drawn as alpha-blended quads. Needs a current GL context.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

namespace cartpole {

class GlProgram;

class HudText {
 public:
  // Throws cartpole::Error naming the font file if FreeType cannot load it.
  HudText(const std::string& font_path, int pixel_size);
  ~HudText();
  HudText(const HudText&) = delete;
  HudText& operator=(const HudText&) = delete;

  // Pixel coordinates from the top-left corner of a width x height frame; (x, y) is the left
  // end of the text's baseline.
  void draw_text(const std::string& text, float x, float y, const Eigen::Vector4f& rgba, int width,
                 int height) const;
  void draw_rectangle(float x, float y, float w, float h, const Eigen::Vector4f& rgba, int width,
                      int height) const;
  float text_width(const std::string& text) const;
  int line_height() const { return line_height_; }

 private:
  struct Glyph {
    float u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // atlas texture coordinates
    int width = 0, height = 0, bearing_x = 0, bearing_y = 0;
    float advance = 0;  // pixels
  };
  void draw_quads(const std::vector<float>& vertices, const Eigen::Vector4f& rgba, int width, int height) const;

  static constexpr int first_char = 32;
  static constexpr int last_char = 126;
  std::array<Glyph, last_char - first_char + 1> glyphs_{};
  float white_u_ = 0, white_v_ = 0;  // a texel of full coverage, for solid panels
  int line_height_ = 0;
  unsigned texture_ = 0;
  unsigned vertex_array_ = 0;
  unsigned vertex_buffer_ = 0;
  std::unique_ptr<GlProgram> program_;
};

}  // namespace cartpole
