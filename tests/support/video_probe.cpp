#include "support/video_probe.hpp"

#include <memory>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace voltra::test {
namespace {

void check(int result, const char* call) {
  if (result >= 0) return;
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(result, text, sizeof(text));
  throw std::runtime_error(std::string(call) + ": " + text);
}

struct Input {
  AVFormatContext* format = nullptr;
  AVCodecContext* decoder = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;
  ~Input() {
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&decoder);
    avformat_close_input(&format);
  }
};

void receiveFrames(Input& in, VideoProbe& probe) {
  while (true) {
    const int result = avcodec_receive_frame(in.decoder, in.frame);
    if (result == AVERROR(EAGAIN) || result == AVERROR_EOF) return;
    check(result, "avcodec_receive_frame");
    ++probe.decodedFrames;
    in.scaler = sws_getCachedContext(in.scaler, in.frame->width, in.frame->height, AVPixelFormat(in.frame->format),
                                     in.frame->width, in.frame->height, AV_PIX_FMT_RGBA,
                                     SWS_BILINEAR | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
    if (!in.scaler) throw std::runtime_error("sws_getCachedContext failed");
    std::vector<uint8_t> rgba(std::size_t(in.frame->width) * in.frame->height * 4);
    uint8_t* planes[1] = {rgba.data()};
    const int strides[1] = {in.frame->width * 4};
    sws_scale(in.scaler, in.frame->data, in.frame->linesize, 0, in.frame->height, planes, strides);
    probe.rgba.push_back(std::move(rgba));
    av_frame_unref(in.frame);
  }
}

}  // namespace

VideoProbe probeVideo(const std::filesystem::path& path) {
  Input in;
  check(avformat_open_input(&in.format, path.c_str(), nullptr, nullptr), "avformat_open_input");
  check(avformat_find_stream_info(in.format, nullptr), "avformat_find_stream_info");
  const AVCodec* codec = nullptr;
  const int index = av_find_best_stream(in.format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  check(index, "av_find_best_stream");
  const AVStream* stream = in.format->streams[index];
  VideoProbe probe;
  probe.codec = codec->name;
  probe.width = stream->codecpar->width;
  probe.height = stream->codecpar->height;
  probe.pixelFormat = av_get_pix_fmt_name(AVPixelFormat(stream->codecpar->format));
  probe.fps = av_q2d(stream->avg_frame_rate);
  probe.durationSeconds = double(stream->duration) * av_q2d(stream->time_base);
  probe.streamFrames = stream->nb_frames;

  in.decoder = avcodec_alloc_context3(codec);
  if (!in.decoder) throw std::runtime_error("avcodec_alloc_context3 failed");
  check(avcodec_parameters_to_context(in.decoder, stream->codecpar), "avcodec_parameters_to_context");
  check(avcodec_open2(in.decoder, codec, nullptr), "avcodec_open2");
  in.frame = av_frame_alloc();
  in.packet = av_packet_alloc();
  while (av_read_frame(in.format, in.packet) >= 0) {
    if (in.packet->stream_index == index) {
      check(avcodec_send_packet(in.decoder, in.packet), "avcodec_send_packet");
      receiveFrames(in, probe);
    }
    av_packet_unref(in.packet);
  }
  check(avcodec_send_packet(in.decoder, nullptr), "avcodec_send_packet (flush)");
  receiveFrames(in, probe);
  return probe;
}

}  // namespace voltra::test
