#include <algorithm>
#include <cmath>
#include <string>

#include "render/render_error.hpp"
#include "render/video_encoder.hpp"

#if SWARMBOX_HAVE_LIBAV
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}
#endif

namespace swarmbox::render {

#if SWARMBOX_HAVE_LIBAV

namespace {

std::string av_error(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, text, sizeof text);
  return text;
}

/// libx264 first (Debian's and Ubuntu's libavcodec have it), then any other H.264 encoder.
const AVCodec* find_h264_encoder() {
  for (const char* name : {"libx264", "libopenh264"})
    if (const AVCodec* codec = avcodec_find_encoder_by_name(name)) return codec;
  return avcodec_find_encoder(AV_CODEC_ID_H264);
}

class Mp4Writer final : public FrameSink {
 public:
  Mp4Writer(const std::string& path, int width, int height, double fps) : path_(path) {
    av_log_set_level(AV_LOG_ERROR);  // no encoder chatter on the terminal
    const AVCodec* codec = find_h264_encoder();
    if (codec == nullptr) throw RenderError(mp4_unavailable());
    check(avformat_alloc_output_context2(&format_, nullptr, "mp4", path.c_str()), "no MP4 muxer");
    stream_ = avformat_new_stream(format_, nullptr);
    codec_ = avcodec_alloc_context3(codec);
    frame_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (stream_ == nullptr || codec_ == nullptr || frame_ == nullptr || packet_ == nullptr)
      throw RenderError("render: cannot write " + path_ + ": out of memory");
    const AVRational rate = av_d2q(fps, 100000);
    codec_->width = width;
    codec_->height = height;
    codec_->pix_fmt = AV_PIX_FMT_YUV420P;  // what every player decodes
    codec_->framerate = rate;
    codec_->time_base = av_inv_q(rate);
    codec_->gop_size = std::max(1, static_cast<int>(std::lround(2 * fps)));  // seekable every 2 s
    // swscale converts with the BT.601 matrix: say so, so players do not guess.
    codec_->colorspace = AVCOL_SPC_SMPTE170M;
    codec_->color_primaries = AVCOL_PRI_SMPTE170M;
    codec_->color_trc = AVCOL_TRC_SMPTE170M;
    codec_->color_range = AVCOL_RANGE_MPEG;
    if ((format_->oformat->flags & AVFMT_GLOBALHEADER) != 0)
      codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    AVDictionary* options = nullptr;
    if (std::string(codec->name) == "libx264") {
      av_dict_set(&options, "preset", "medium", 0);
      av_dict_set(&options, "tune", "animation", 0);  // flat colours and sharp lines
      av_dict_set(&options, "crf", "23", 0);
    }
    const int opened = avcodec_open2(codec_, codec, &options);
    av_dict_free(&options);
    check(opened, std::string("cannot open the H.264 encoder ") + codec->name);
    check(avcodec_parameters_from_context(stream_->codecpar, codec_), "codec parameters");
    stream_->time_base = codec_->time_base;
    stream_->avg_frame_rate = rate;
    check(avio_open(&format_->pb, path.c_str(), AVIO_FLAG_WRITE), "cannot open the file");
    AVDictionary* muxer = nullptr;
    av_dict_set(&muxer, "movflags", "+faststart", 0);
    const int header = avformat_write_header(format_, &muxer);
    av_dict_free(&muxer);
    check(header, "cannot write the MP4 header");
    frame_->format = AV_PIX_FMT_YUV420P;
    frame_->width = width;
    frame_->height = height;
    check(av_frame_get_buffer(frame_, 0), "frame buffer");
    scaler_ = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                             SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
    if (scaler_ == nullptr) throw RenderError("render: cannot write " + path_ + ": swscale");
  }

  ~Mp4Writer() override {
    sws_freeContext(scaler_);
    av_packet_free(&packet_);
    av_frame_free(&frame_);
    avcodec_free_context(&codec_);
    if (format_ != nullptr) {
      if (format_->pb != nullptr) avio_closep(&format_->pb);
      avformat_free_context(format_);
    }
  }

  void add(const Image& image) override {
    check(av_frame_make_writable(frame_), "frame buffer");
    const std::uint8_t* planes[1] = {image.rgb.data()};
    const int strides[1] = {3 * image.width};
    sws_scale(scaler_, planes, strides, 0, image.height, frame_->data, frame_->linesize);
    frame_->pts = next_pts_++;
    encode(frame_);
  }

  void finish() override {
    encode(nullptr);
    check(av_write_trailer(format_), "cannot finish the MP4");
    check(avio_closep(&format_->pb), "cannot close the file");
  }

 private:
  void check(int code, const std::string& what) const {
    if (code < 0)
      throw RenderError("render: cannot write " + path_ + ": " + what + " (" + av_error(code) +
                        ")");
  }

  void encode(AVFrame* frame) {
    check(avcodec_send_frame(codec_, frame), "H.264 encoder");
    for (;;) {
      const int got = avcodec_receive_packet(codec_, packet_);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got, "H.264 encoder");
      av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      check(av_interleaved_write_frame(format_, packet_), "cannot write a frame (disk full?)");
    }
  }

  std::string path_;
  AVFormatContext* format_ = nullptr;
  AVStream* stream_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* scaler_ = nullptr;
  std::int64_t next_pts_ = 0;
};

}  // namespace

std::string mp4_unavailable() {
  if (find_h264_encoder() != nullptr) return "";
  return "render: this system's libavcodec has no H.264 encoder (Debian's and Ubuntu's include "
         "libx264; Fedora's ffmpeg-free does not: use RPM Fusion's ffmpeg-libs), or write a GIF "
         "instead: --video FILE.gif";
}

std::unique_ptr<FrameSink> open_mp4(const std::string& path, int width, int height, double fps) {
  return std::make_unique<Mp4Writer>(path, width, height, fps);
}

#else  // built without libavcodec

std::string mp4_unavailable() {
  return "render: this swarmbox was built without libavcodec/libavformat, so it cannot write "
         "MP4; install libavcodec-dev libavformat-dev libswscale-dev (Debian) and rebuild, or "
         "write a GIF instead: --video FILE.gif";
}

std::unique_ptr<FrameSink> open_mp4(const std::string&, int, int, double) {
  throw RenderError(mp4_unavailable());
}

#endif

}  // namespace swarmbox::render
