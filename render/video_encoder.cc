#include "render/video_encoder.h"

#include <unistd.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

std::string av_message(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

struct VideoEncoder::State {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  bool header_written = false;

  ~State() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(scaler);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }
};

VideoEncoder::VideoEncoder(const std::string& path, const VideoEncoderOptions& options)
    : path_(path),
      temporary_path_(path + ".partial-" + std::to_string(::getpid())),
      options_(options),
      state_(std::make_unique<State>()) {
  av_log_set_level(AV_LOG_ERROR);
  if (options.width % 2 != 0 || options.height % 2 != 0) {
    throw Error(path + ": H.264 yuv420p needs an even width and height (got " + std::to_string(options.width) +
                "x" + std::to_string(options.height) + "); odd sizes are refused, not padded");
  }
  State& s = *state_;
  int rc = avformat_alloc_output_context2(&s.format, nullptr, "mp4", temporary_path_.c_str());
  if (rc < 0) throw Error(path + ": cannot set up the MP4 muxer: " + av_message(rc));
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (codec == nullptr) throw Error("libavcodec: the libx264 encoder is not available (install libavcodec59 with x264)");
  s.stream = avformat_new_stream(s.format, nullptr);
  s.codec = avcodec_alloc_context3(codec);
  if (s.stream == nullptr || s.codec == nullptr) throw Error(path + ": out of memory setting up the encoder");
  const AVRational rate = av_d2q(options.fps, 100000);
  s.codec->width = options.width;
  s.codec->height = options.height;
  s.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  s.codec->time_base = av_inv_q(rate);
  s.codec->framerate = rate;
  if ((s.format->oformat->flags & AVFMT_GLOBALHEADER) != 0) s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (av_opt_set(s.codec->priv_data, "preset", options.preset.c_str(), 0) < 0) {
    throw Error("video: preset '" + options.preset + "' is not an x264 preset");
  }
  if (av_opt_set(s.codec->priv_data, "crf", std::to_string(options.crf).c_str(), 0) < 0) {
    throw Error("video: crf " + std::to_string(options.crf) + " is refused by x264 (expected 0-51)");
  }
  rc = avcodec_open2(s.codec, codec, nullptr);
  if (rc < 0) {
    throw Error("video: libx264 refuses the settings (" + std::to_string(options.width) + "x" +
                std::to_string(options.height) + ", preset '" + options.preset + "'): " + av_message(rc));
  }
  rc = avcodec_parameters_from_context(s.stream->codecpar, s.codec);
  if (rc < 0) throw Error(path + ": cannot copy the encoder parameters: " + av_message(rc));
  s.stream->time_base = s.codec->time_base;
  s.stream->avg_frame_rate = rate;
  rc = avio_open(&s.format->pb, temporary_path_.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) throw Error(path + ": cannot write the video: " + av_message(rc));
  rc = avformat_write_header(s.format, nullptr);
  if (rc < 0) {
    std::error_code ignored;
    std::filesystem::remove(temporary_path_, ignored);
    throw Error(path + ": cannot write the MP4 header: " + av_message(rc));
  }
  s.header_written = true;
  s.scaler = sws_getContext(options.width, options.height, AV_PIX_FMT_RGBA, options.width, options.height,
                            AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
  if (s.scaler == nullptr || s.frame == nullptr || s.packet == nullptr) {
    throw Error(path + ": out of memory setting up the encoder");
  }
  s.frame->format = AV_PIX_FMT_YUV420P;
  s.frame->width = options.width;
  s.frame->height = options.height;
  rc = av_frame_get_buffer(s.frame, 0);
  if (rc < 0) throw Error(path + ": cannot allocate a video frame: " + av_message(rc));
  const size_t frame_bytes = static_cast<size_t>(options.width) * static_cast<size_t>(options.height) * 4;
  slot_.resize(frame_bytes);
  working_.resize(frame_bytes);
  worker_ = std::thread([this] { work(); });
}

void VideoEncoder::stop_worker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void VideoEncoder::work() {
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return slot_full_ || stopping_; });
      if (!slot_full_) return;  // stopping, and every handed-over frame is encoded
      slot_.swap(working_);
      slot_full_ = false;
    }
    changed_.notify_all();
    try {
      encode(working_.data());
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      worker_error_ = std::current_exception();
      stopping_ = true;
      changed_.notify_all();
      return;
    }
  }
}

VideoEncoder::~VideoEncoder() {
  stop_worker();
  if (!finished_) {
    state_.reset();  // closes the file before removing it
    std::error_code ignored;
    std::filesystem::remove(temporary_path_, ignored);
  }
}

void VideoEncoder::drain(bool flushing) {
  State& s = *state_;
  for (;;) {
    const int rc = avcodec_receive_packet(s.codec, s.packet);
    if (rc == AVERROR(EAGAIN) || (flushing && rc == AVERROR_EOF)) return;
    if (rc < 0) throw Error(path_ + ": H.264 encoding failed: " + av_message(rc));
    s.packet->duration = 1;  // one frame, in the codec time base (otherwise the last frame has none)
    av_packet_rescale_ts(s.packet, s.codec->time_base, s.stream->time_base);
    s.packet->stream_index = s.stream->index;
    const int written = av_interleaved_write_frame(s.format, s.packet);
    if (written < 0) throw Error(path_ + ": cannot write the video: " + av_message(written));
  }
}

void VideoEncoder::write_frame(const std::uint8_t* rgba) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !slot_full_ || worker_error_; });
    if (worker_error_) std::rethrow_exception(worker_error_);
    std::copy(rgba, rgba + slot_.size(), slot_.begin());
    slot_full_ = true;
  }
  changed_.notify_all();
}

void VideoEncoder::encode(const std::uint8_t* rgba) {
  State& s = *state_;
  const int rc = av_frame_make_writable(s.frame);
  if (rc < 0) throw Error(path_ + ": cannot reuse the video frame: " + av_message(rc));
  // Bottom row first in memory: start at the last row and walk up with a negative stride.
  const std::uint8_t* source = rgba + static_cast<size_t>(options_.height - 1) * static_cast<size_t>(options_.width) * 4;
  const int stride = -4 * options_.width;
  sws_scale(s.scaler, &source, &stride, 0, options_.height, s.frame->data, s.frame->linesize);
  s.frame->pts = frame_index_++;
  const int sent = avcodec_send_frame(s.codec, s.frame);
  if (sent < 0) throw Error(path_ + ": H.264 encoding failed: " + av_message(sent));
  drain(false);
}

void VideoEncoder::finish() {
  stop_worker();  // after the frames already handed over are encoded
  if (worker_error_) std::rethrow_exception(worker_error_);
  State& s = *state_;
  const int sent = avcodec_send_frame(s.codec, nullptr);
  if (sent < 0) throw Error(path_ + ": H.264 encoding failed: " + av_message(sent));
  drain(true);
  int rc = av_write_trailer(s.format);
  if (rc < 0) throw Error(path_ + ": cannot write the MP4 trailer: " + av_message(rc));
  rc = avio_closep(&s.format->pb);
  if (rc < 0) throw Error(path_ + ": cannot close the video: " + av_message(rc));
  std::error_code error;
  std::filesystem::rename(temporary_path_, path_, error);
  if (error) throw Error(path_ + ": cannot move the finished video into place: " + error.message());
  finished_ = true;
}

}  // namespace cartpole
