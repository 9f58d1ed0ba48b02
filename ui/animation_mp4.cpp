// The MP4 video of ui/animation_encoder.h, through FFmpeg's libraries when FPI Lab was
// configured with them (FPI_WITH_FFMPEG); without them openMp4Encoder refuses.

#include "core/output_file.h"
#include "ui/animation_encoder.h"

#ifdef FPI_HAVE_FFMPEG
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}
#endif

namespace fpi::ui {

#ifdef FPI_HAVE_FFMPEG
namespace {

const AVCodec* videoEncoder() {
  if (const AVCodec* c = avcodec_find_encoder_by_name("libx264")) return c;
  if (const AVCodec* c = avcodec_find_encoder(AV_CODEC_ID_H264)) return c;
  return avcodec_find_encoder(AV_CODEC_ID_MPEG4);
}

std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

class Mp4Encoder final : public FrameEncoder {
 public:
  Mp4Encoder(const std::filesystem::path& file, QSize size, int fps) : file_(file), size_(size) {
    try {
      open(fps);
    } catch (...) {
      release();  // the destructor of an object whose constructor threw does not run
      throw;
    }
  }

  ~Mp4Encoder() override { release(); }

 private:
  void open(int fps) {
    const std::filesystem::path& file = file_;
    const QSize size = size_;
    av_log_set_level(AV_LOG_ERROR);  // the encoder's statistics are no business of stderr
    const AVCodec* codec = videoEncoder();
    if (!codec) fail("libavcodec has neither an H.264 nor an MPEG-4 encoder");
    check(avformat_alloc_output_context2(&format_, nullptr, "mp4", file.c_str()));
    stream_ = avformat_new_stream(format_, nullptr);
    context_ = avcodec_alloc_context3(codec);
    frame_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (!stream_ || !context_ || !frame_ || !packet_) fail("out of memory");
    context_->width = size.width();
    context_->height = size.height();
    context_->pix_fmt = AV_PIX_FMT_YUV420P;
    context_->time_base = AVRational{1, fps};
    context_->framerate = AVRational{fps, 1};
    context_->gop_size = 2 * fps;
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) context_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (codec->id == AV_CODEC_ID_H264) {
      av_opt_set(context_->priv_data, "preset", "medium", 0);
      av_opt_set(context_->priv_data, "tune", "animation", 0);  // flat areas and sharp lines
      av_opt_set(context_->priv_data, "crf", "20", 0);
    } else {
      context_->bit_rate = static_cast<std::int64_t>(size.width()) * size.height() * fps / 4;
      context_->max_b_frames = 0;
    }
    check(avcodec_open2(context_, codec, nullptr));
    check(avcodec_parameters_from_context(stream_->codecpar, context_));
    stream_->time_base = context_->time_base;
    check(avio_open(&format_->pb, file.c_str(), AVIO_FLAG_WRITE));
    check(avformat_write_header(format_, nullptr));
    frame_->format = AV_PIX_FMT_YUV420P;
    frame_->width = size.width();
    frame_->height = size.height();
    check(av_frame_get_buffer(frame_, 0));
    // QImage::Format_RGB32 is 0xffRRGGBB in native byte order: B, G, R, A in memory here.
    scale_ =
        sws_getContext(size.width(), size.height(), Q_BYTE_ORDER == Q_LITTLE_ENDIAN ? AV_PIX_FMT_BGRA : AV_PIX_FMT_ARGB,
                       size.width(), size.height(), AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr, nullptr);
    if (!scale_) fail("no conversion to yuv420p");
  }

  void release() {
    sws_freeContext(scale_);
    scale_ = nullptr;
    av_packet_free(&packet_);
    av_frame_free(&frame_);
    avcodec_free_context(&context_);
    if (format_ && format_->pb) avio_closep(&format_->pb);
    avformat_free_context(format_);
    format_ = nullptr;
  }

 public:
  void add(const QImage& image) override {
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    if (rgb.size() != size_) fail("a frame of another size");
    check(av_frame_make_writable(frame_));
    const uint8_t* source[1] = {rgb.constBits()};
    const int stride[1] = {static_cast<int>(rgb.bytesPerLine())};
    sws_scale(scale_, source, stride, 0, size_.height(), frame_->data, frame_->linesize);
    frame_->pts = next_++;
    check(avcodec_send_frame(context_, frame_));
    drain();
  }

  void finish() override {
    check(avcodec_send_frame(context_, nullptr));
    drain();
    check(av_write_trailer(format_));
    check(avio_closep(&format_->pb));
  }

 private:
  void drain() {
    for (;;) {
      const int got = avcodec_receive_packet(context_, packet_);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got);
      // Each frame lasts one tick: without a duration the MP4 edit list ends where the last
      // frame starts, and players (and libavformat) drop that frame.
      if (packet_->duration <= 0) packet_->duration = 1;
      av_packet_rescale_ts(packet_, context_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      check(av_interleaved_write_frame(format_, packet_));
    }
  }
  void check(int code) {
    if (code < 0) fail(avError(code));
  }
  [[noreturn]] void fail(const std::string& why) { throw OutputError("cannot write '" + file_.string() + "': " + why); }

  std::filesystem::path file_;
  QSize size_;
  AVFormatContext* format_ = nullptr;
  AVStream* stream_ = nullptr;
  AVCodecContext* context_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* scale_ = nullptr;
  std::int64_t next_ = 0;
};

}  // namespace

bool haveMp4Encoder() { return videoEncoder() != nullptr; }
QString mp4Encoder() {
  const AVCodec* c = videoEncoder();
  return c ? QString::fromLatin1(c->name) : QString();
}
std::unique_ptr<FrameEncoder> openMp4Encoder(const std::filesystem::path& file, QSize size, int fps) {
  return std::make_unique<Mp4Encoder>(file, size, fps);
}

#else

bool haveMp4Encoder() { return false; }
QString mp4Encoder() { return {}; }
std::unique_ptr<FrameEncoder> openMp4Encoder(const std::filesystem::path& file, QSize, int) {
  throw OutputError("cannot write '" + file.string() + "': this build of FPI Lab has no MP4 (FFmpeg) support");
}

#endif

}  // namespace fpi::ui
