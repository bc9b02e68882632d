// MP4 through libavformat's muxer, libavcodec's encoder and libswscale's RGBA -> YUV 4:2:0
// conversion (BT.601, limited range, as the stream's colour tags say). Every libav call is
// checked; a failure names the call and av_strerror's text.
#include "io/video_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdarg>
#include <mutex>
#include <random>
#include <string_view>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "core/error.hpp"
#include "core/log.hpp"

namespace voltra::io {
namespace {

namespace fs = std::filesystem;

std::string avError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof(text));
  return text;
}

// libav prints to stderr by default; voltra's errors are its own one line, so libav's
// messages go to the debug log (-vv) instead.
void routeLog(void* object, int level, const char* format, va_list arguments) {
  if (level > AV_LOG_INFO || log::level() < log::Level::kDebug) return;
  char line[1024];
  int printPrefix = 1;
  av_log_format_line2(object, level, format, arguments, line, sizeof(line), &printPrefix);
  std::string_view text(line);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
  if (!text.empty()) log::debug("libav: ", text);
}

void routeLibavLog() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_callback(routeLog); });
}

struct FormatRelease {
  void operator()(AVFormatContext* format) const {
    if (format->pb && !(format->oformat->flags & AVFMT_NOFILE)) avio_closep(&format->pb);
    avformat_free_context(format);
  }
};
struct CodecRelease {
  void operator()(AVCodecContext* codec) const { avcodec_free_context(&codec); }
};
struct FrameRelease {
  void operator()(AVFrame* frame) const { av_frame_free(&frame); }
};
struct PacketRelease {
  void operator()(AVPacket* packet) const { av_packet_free(&packet); }
};
struct ScalerRelease {
  void operator()(SwsContext* scaler) const { sws_freeContext(scaler); }
};

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

const AVCodec* chooseEncoder(VideoCodec codec, const fs::path& path) {
  if (codec != VideoCodec::kMpeg4) {
    if (const AVCodec* h264 = avcodec_find_encoder_by_name("libx264")) return h264;
    if (codec == VideoCodec::kH264) fail("video '", path.string(), "': libavcodec has no libx264 encoder for H.264");
    log::warning("libavcodec has no libx264 encoder: '", path.string(), "' is written as MPEG-4 part 2");
  }
  const AVCodec* mpeg4 = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  if (!mpeg4) fail("video '", path.string(), "': libavcodec has neither libx264 nor an MPEG-4 encoder");
  return mpeg4;
}

}  // namespace

void checkVideoPath(const fs::path& path) {
  if (lowerExtension(path) != ".mp4")
    fail("output '", path.string(), "': unknown video type '", path.extension().string(), "' (use .mp4)");
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    fail("output '", path.string(), "': folder '", parent.string(), "' does not exist");
  if (fs::is_directory(path, ec)) fail("output '", path.string(), "' is a directory");
}

struct VideoWriter::State {
  fs::path target;
  fs::path temporary;
  int width = 0, height = 0;            // of the frames given
  int videoWidth = 0, videoHeight = 0;  // rounded up to even
  std::unique_ptr<AVFormatContext, FormatRelease> format;
  std::unique_ptr<AVCodecContext, CodecRelease> encoder;
  AVStream* stream = nullptr;  // owned by `format`
  std::unique_ptr<AVFrame, FrameRelease> frame;
  std::unique_ptr<AVPacket, PacketRelease> packet;
  std::unique_ptr<SwsContext, ScalerRelease> scaler;
  std::vector<uint8_t> padded;  // RGBA8 at the video's size
  int64_t frames = 0;
  bool finished = false;

  ~State() {
    format.reset();  // closes the file before it is removed
    if (!finished && !temporary.empty()) {
      std::error_code ec;
      fs::remove(temporary, ec);
    }
  }

  // Throws "cannot write video '<target>': <call>: <av_strerror>" for a negative result.
  void check(int result, std::string_view call) const {
    if (result < 0) fail("cannot write video '", target.string(), "': ", call, ": ", avError(result));
  }

  // Sends `input` (null: flush) and writes every packet the encoder hands back.
  void encode(const AVFrame* input) {
    check(avcodec_send_frame(encoder.get(), input), "avcodec_send_frame");
    while (true) {
      const int received = avcodec_receive_packet(encoder.get(), packet.get());
      if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
      check(received, "avcodec_receive_packet");
      av_packet_rescale_ts(packet.get(), encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format.get(), packet.get()), "av_interleaved_write_frame");
    }
  }
};

VideoWriter::VideoWriter(const fs::path& path, int width, int height, VideoOptions options)
    : state_(std::make_unique<State>()) {
  routeLibavLog();
  checkVideoPath(path);
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    fail("video '", path.string(), "': frames of ", width, "x", height, " pixels (must be 1 to 16384 each)");
  if (!(std::isfinite(options.fps) && options.fps > 0.0 && options.fps <= 1000.0))
    fail("video '", path.string(), "': frame rate ", options.fps, " (must be in (0, 1000] frames per second)");
  State& s = *state_;
  s.target = path;
  s.width = width;
  s.height = height;
  s.videoWidth = width + (width & 1);
  s.videoHeight = height + (height & 1);
  // MPEG-4 part 2 allows time-base denominators up to 65535.
  const AVRational frameRate = av_d2q(options.fps, 65535);
  const AVCodec* codec = chooseEncoder(options.codec, path);

  std::random_device random;
  s.temporary = path.parent_path() / concat(".", path.stem().string(), ".partial-", random(), ".mp4");
  AVFormatContext* format = nullptr;
  s.check(avformat_alloc_output_context2(&format, nullptr, "mp4", s.temporary.c_str()),
          "avformat_alloc_output_context2");
  s.format.reset(format);

  s.encoder.reset(avcodec_alloc_context3(codec));
  if (!s.encoder) s.check(AVERROR(ENOMEM), "avcodec_alloc_context3");
  AVCodecContext& e = *s.encoder;
  e.width = s.videoWidth;
  e.height = s.videoHeight;
  e.pix_fmt = AV_PIX_FMT_YUV420P;
  e.time_base = av_inv_q(frameRate);
  e.framerate = frameRate;
  e.color_range = AVCOL_RANGE_MPEG;  // what swscale's RGB -> YUV writes by default
  e.colorspace = AVCOL_SPC_SMPTE170M;
  if (s.format->oformat->flags & AVFMT_GLOBALHEADER) e.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (codec->id == AV_CODEC_ID_H264) {
    // CRF 18: visually lossless for rendered images; "medium" is x264's default speed.
    s.check(av_opt_set(e.priv_data, "preset", "medium", 0), "av_opt_set(preset)");
    s.check(av_opt_set(e.priv_data, "crf", "18", 0), "av_opt_set(crf)");
  } else {
    e.flags |= AV_CODEC_FLAG_QSCALE;  // constant quality: quantiser 2 of 1..31
    e.global_quality = FF_QP2LAMBDA * 2;
  }
  s.check(avcodec_open2(&e, codec, nullptr), concat("avcodec_open2(", codec->name, ")"));

  s.stream = avformat_new_stream(s.format.get(), nullptr);
  if (!s.stream) s.check(AVERROR(ENOMEM), "avformat_new_stream");
  s.stream->time_base = e.time_base;
  s.stream->avg_frame_rate = frameRate;
  s.check(avcodec_parameters_from_context(s.stream->codecpar, &e), "avcodec_parameters_from_context");

  s.check(avio_open(&s.format->pb, s.temporary.c_str(), AVIO_FLAG_WRITE), "avio_open");
  AVDictionary* muxerOptions = nullptr;
  av_dict_set(&muxerOptions, "movflags", "+faststart", 0);  // the index first: playable while it loads
  const int header = avformat_write_header(s.format.get(), &muxerOptions);
  av_dict_free(&muxerOptions);
  s.check(header, "avformat_write_header");

  s.frame.reset(av_frame_alloc());
  s.packet.reset(av_packet_alloc());
  if (!s.frame || !s.packet) s.check(AVERROR(ENOMEM), "av_frame_alloc");
  s.frame->format = e.pix_fmt;
  s.frame->width = e.width;
  s.frame->height = e.height;
  s.check(av_frame_get_buffer(s.frame.get(), 0), "av_frame_get_buffer");
  s.scaler.reset(sws_getContext(s.videoWidth, s.videoHeight, AV_PIX_FMT_RGBA, s.videoWidth, s.videoHeight,
                                AV_PIX_FMT_YUV420P, SWS_BILINEAR | SWS_ACCURATE_RND, nullptr, nullptr, nullptr));
  if (!s.scaler) fail("cannot write video '", path.string(), "': sws_getContext: no RGBA to YUV 4:2:0 conversion");
  s.padded.resize(std::size_t(s.videoWidth) * s.videoHeight * 4);
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::addFrame(std::span<const uint8_t> rgba) {
  State& s = *state_;
  if (s.finished) fail("video '", s.target.string(), "': a frame after finish()");
  if (rgba.size() != std::size_t(s.width) * s.height * 4)
    fail("video '", s.target.string(), "': a frame of ", rgba.size() / 4, " pixels, not ", s.width, "x", s.height);
  // Copy into the even-sized buffer, repeating the last column and row where padded.
  const std::size_t rowBytes = std::size_t(s.width) * 4;
  for (int y = 0; y < s.videoHeight; ++y) {
    const uint8_t* source = rgba.data() + std::size_t(std::min(y, s.height - 1)) * rowBytes;
    uint8_t* row = s.padded.data() + std::size_t(y) * s.videoWidth * 4;
    std::copy(source, source + rowBytes, row);
    if (s.videoWidth > s.width) std::copy(source + rowBytes - 4, source + rowBytes, row + rowBytes);
  }
  s.check(av_frame_make_writable(s.frame.get()), "av_frame_make_writable");
  const uint8_t* planes[1] = {s.padded.data()};
  const int strides[1] = {s.videoWidth * 4};
  const int rows = sws_scale(s.scaler.get(), planes, strides, 0, s.videoHeight, s.frame->data, s.frame->linesize);
  if (rows != s.videoHeight) s.check(rows < 0 ? rows : AVERROR_BUG, "sws_scale");
  s.frame->pts = s.frames++;
  s.encode(s.frame.get());
}

void VideoWriter::addFrame(std::span<const float> rgba) {
  std::vector<uint8_t> bytes(rgba.size());
  std::transform(rgba.begin(), rgba.end(), bytes.begin(), [](float v) {
    const float unit = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
    return uint8_t(std::lround(unit * 255.0f));
  });
  addFrame(std::span<const uint8_t>(bytes));
}

void VideoWriter::finish() {
  State& s = *state_;
  if (s.finished) return;
  if (s.frames == 0) fail("video '", s.target.string(), "': no frames to write");
  s.encode(nullptr);
  s.check(av_write_trailer(s.format.get()), "av_write_trailer");
  s.check(avio_closep(&s.format->pb), "avio_closep");
  std::error_code ec;
  fs::rename(s.temporary, s.target, ec);
  if (ec) fail("cannot move the video into place at '", s.target.string(), "': ", ec.message());
  s.finished = true;
}

std::string VideoWriter::encoderName() const { return state_->encoder->codec->name; }
int VideoWriter::frameCount() const { return int(state_->frames); }
int VideoWriter::videoWidth() const { return state_->videoWidth; }
int VideoWriter::videoHeight() const { return state_->videoHeight; }

}  // namespace voltra::io
