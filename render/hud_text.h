// Screen-space text and panels for the HUD and the rail's distance labels. Glyphs are rasterized
// once by FreeType from a TrueType font (DejaVu Sans from Debian's fonts-dejavu-core) into a
// single-channel atlas texture and drawn as alpha-blended quads. Text and panels are queued and
// drawn in one call by flush(): on llvmpipe each buffer upload between draws costs a scene
// flush, which with a multisampled target costs more than the text itself. Needs a current GL
// context.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace cartpole {

class GlProgram;

class HudText {
 public:
  // Throws cartpole::Error naming the font file if FreeType cannot load it.
  HudText(const std::string& font_path, int pixel_size);
  ~HudText();
  HudText(const HudText&) = delete;
  HudText& operator=(const HudText&) = delete;

  // Queues text at pixel coordinates from the top-left corner; (x, y) is the left end of the
  // text's baseline. Later items draw over earlier ones.
  void add_text(const std::string& text, float x, float y, const Eigen::Vector4f& rgba);
  void add_rectangle(float x, float y, float w, float h, const Eigen::Vector4f& rgba);
  // Draws everything queued over the frame (width x height pixels) and empties the queue.
  void flush(int width, int height);
  float text_width(const std::string& text) const;
  int line_height() const { return line_height_; }

 private:
  struct Glyph {
    float u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // atlas texture coordinates
    int width = 0, height = 0, bearing_x = 0, bearing_y = 0;
    float advance = 0;  // pixels
  };
  void add_quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1,
                const Eigen::Vector4f& rgba);
  std::vector<float> queued_;  // per vertex: pixel x y, atlas u v, r g b a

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
