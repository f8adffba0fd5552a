#include "tests/render/mp4_probe.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
}

#include <stdexcept>

namespace cartpole::testing {

Mp4Probe probe_video(const std::string& path) {
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) {
    throw std::runtime_error("cannot open " + path);
  }
  Mp4Probe probe;
  AVCodecContext* codec = nullptr;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  try {
    if (avformat_find_stream_info(format, nullptr) < 0) throw std::runtime_error("no stream info in " + path);
    const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (index < 0) throw std::runtime_error("no video stream in " + path);
    const AVStream* stream = format->streams[index];
    probe.container = format->iformat->name;
    probe.codec = avcodec_get_name(stream->codecpar->codec_id);
    const char* pixel_format = av_get_pix_fmt_name(static_cast<AVPixelFormat>(stream->codecpar->format));
    probe.pixel_format = pixel_format != nullptr ? pixel_format : "";
    probe.width = stream->codecpar->width;
    probe.height = stream->codecpar->height;
    probe.stream_duration = static_cast<double>(stream->duration) * av_q2d(stream->time_base);
    probe.container_duration = static_cast<double>(format->duration) / AV_TIME_BASE;
    probe.frame_rate = av_q2d(stream->avg_frame_rate);

    const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
    if (decoder == nullptr) throw std::runtime_error("no decoder for " + probe.codec);
    codec = avcodec_alloc_context3(decoder);
    avcodec_parameters_to_context(codec, stream->codecpar);
    if (avcodec_open2(codec, decoder, nullptr) < 0) throw std::runtime_error("cannot open the decoder");
    auto receive = [&] {
      while (avcodec_receive_frame(codec, frame) == 0) ++probe.decoded_frames;
    };
    while (av_read_frame(format, packet) >= 0) {
      if (packet->stream_index == index) {
        avcodec_send_packet(codec, packet);
        receive();
      }
      av_packet_unref(packet);
    }
    avcodec_send_packet(codec, nullptr);
    receive();
  } catch (...) {
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
    throw;
  }
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&codec);
  avformat_close_input(&format);
  return probe;
}

}  // namespace cartpole::testing
