#include "render/png_sequence_writer.h"

#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "cartpole/core/error.h"

namespace cartpole {
namespace fs = std::filesystem;
namespace {

bool is_frame_file(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.rfind("frame_", 0) == 0 && p.extension() == ".png";
}

}  // namespace

PngSequenceWriter::PngSequenceWriter(const std::string& directory, int width, int height)
    : directory_(directory),
      temporary_directory_(directory + ".partial-" + std::to_string(::getpid())),
      width_(width),
      height_(height) {
  std::error_code error;
  if (fs::exists(directory_, error)) {
    if (!fs::is_directory(directory_, error)) {
      throw Error(directory_ + ": the PNG frame output must be a directory (found a file)");
    }
    for (const auto& entry : fs::directory_iterator(directory_, error)) {
      if (!is_frame_file(entry.path())) {
        throw Error(directory_ + ": refusing to replace a directory holding other files than frame_*.png (found '" +
                    entry.path().filename().string() + "')");
      }
    }
  }
  fs::create_directories(temporary_directory_, error);
  if (error) throw Error(directory_ + ": cannot create the frame directory: " + error.message());
}

PngSequenceWriter::~PngSequenceWriter() {
  if (!finished_) {
    std::error_code ignored;
    fs::remove_all(temporary_directory_, ignored);
  }
}

void PngSequenceWriter::write_frame(const std::uint8_t* rgba) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06ld.png", frame_index_++);
  const std::string path = temporary_directory_ + "/" + name;
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width_);
  image.height = static_cast<png_uint_32>(height_);
  image.format = PNG_FORMAT_RGBA;
  // A negative row stride: the buffer is bottom row first.
  if (png_image_write_to_file(&image, path.c_str(), 0, rgba, -4 * width_, nullptr) == 0) {
    const std::string reason = image.message;
    png_image_free(&image);
    throw Error(path + ": cannot write the PNG frame: " + reason);
  }
}

void PngSequenceWriter::finish() {
  std::error_code error;
  if (fs::exists(directory_, error)) {
    for (const auto& entry : fs::directory_iterator(directory_, error)) fs::remove(entry.path(), error);
    fs::remove(directory_, error);
    if (error) throw Error(directory_ + ": cannot replace the earlier frames: " + error.message());
  }
  fs::rename(temporary_directory_, directory_, error);
  if (error) throw Error(directory_ + ": cannot move the finished frames into place: " + error.message());
  finished_ = true;
}

}  // namespace cartpole
