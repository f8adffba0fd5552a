// cartpole.VideoWriter: H x W x 3 uint8 frames (CartPoleEnv.render()'s) into an MP4, by the
// in-process H.264 encoder the `cartpole` command writes videos with (render/video_encoder.h).
#include <pybind11/numpy.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "python/src/bindings.h"
#if CARTPOLE_WITH_RENDER
#include "render/video_encoder.h"
#endif

namespace py = pybind11;

namespace cartpole {

#if CARTPOLE_WITH_RENDER
namespace {

class VideoWriter {
 public:
  VideoWriter(const std::string& path, int width, int height, double fps) : width_(width), height_(height) {
    VideoEncoderOptions options;
    options.width = width;
    options.height = height;
    options.fps = fps;
    encoder_ = std::make_unique<VideoEncoder>(path, options);
    rgba_.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  }

  void write(const py::array_t<std::uint8_t, py::array::c_style>& frame) {
    if (!encoder_) throw py::value_error("VideoWriter.write: the writer was closed");
    if (frame.ndim() != 3 || frame.shape(0) != height_ || frame.shape(1) != width_ || frame.shape(2) != 3) {
      throw py::value_error("VideoWriter.write: expected a frame of shape (" + std::to_string(height_) + ", " +
                            std::to_string(width_) + ", 3), uint8");
    }
    // RGB top row first -> RGBA bottom row first (what the encoder takes, as OSMesa leaves frames).
    const std::uint8_t* in = frame.data();
    for (int row = 0; row < height_; ++row) {
      std::uint8_t* out = rgba_.data() + static_cast<size_t>(height_ - 1 - row) * static_cast<size_t>(width_) * 4;
      for (int column = 0; column < width_; ++column, in += 3, out += 4) {
        out[0] = in[0];
        out[1] = in[1];
        out[2] = in[2];
        out[3] = 255;
      }
    }
    encoder_->write_frame(rgba_.data());
    ++frames_;
  }

  void close() {
    if (!encoder_) return;
    encoder_->finish();
    encoder_.reset();
  }

  long frames() const { return frames_; }

 private:
  int width_;
  int height_;
  std::unique_ptr<VideoEncoder> encoder_;
  std::vector<std::uint8_t> rgba_;
  long frames_ = 0;
};

}  // namespace
#endif

void bind_video_writer(py::module_& m) {
#if CARTPOLE_WITH_RENDER
  py::class_<VideoWriter>(m, "VideoWriter",
                          R"(VideoWriter(path, width, height, fps)

Writes H x W x 3 uint8 RGB frames (CartPoleEnv.render()'s) as an H.264 MP4, with the encoder of
cartpole's own videos. The file appears at `path` only on close() (or leaving a `with` block
without an exception); width and height must be even. Raises cartpole.Error when the path cannot
be written.)")
      .def(py::init<const std::string&, int, int, double>(), py::arg("path"), py::arg("width"), py::arg("height"),
           py::arg("fps"))
      .def("write", &VideoWriter::write, py::arg("frame"), "Appends one frame of shape (height, width, 3), uint8.")
      .def("close", &VideoWriter::close, "Finishes the MP4 and publishes it at `path`.")
      .def_property_readonly("frames", &VideoWriter::frames, "frames written so far")
      .def("__enter__", [](VideoWriter& w) -> VideoWriter& { return w; }, "The writer itself.")
      .def(
          "__exit__",
          [](VideoWriter& w, const py::object& type, const py::object&, const py::object&) {
            if (type.is_none()) w.close();
          },
          "close() unless the block raised (then no file is published).");
#else
  (void)m;
#endif
}

}  // namespace cartpole
