#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "render/render_error.hpp"
#include "render/video_encoder.hpp"

#if SWARMBOX_HAVE_LIBAV
#include <dlfcn.h>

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

// libavcodec and its company are loaded when the first video is written, not when swarmbox
// starts: linked, they are some 70 shared libraries that every command (a sweep, a run with
// --no-png, `swarmbox check`) would load and relocate first, about 0.07 s CPU a process. The
// libraries are the ones the build compiled against (the major version of each header's
// library); each function below is looked up by name and called through a pointer of its own
// declared type.
// clang-format off
#define SWARMBOX_LIBAV_FUNCTIONS(X)                                                             \
  X(av_d2q) X(av_dict_free) X(av_dict_set) X(av_frame_alloc) X(av_frame_free)                 \
  X(av_frame_get_buffer) X(av_frame_make_writable) X(av_free) X(av_freep)                     \
  X(av_interleaved_write_frame) X(av_log_set_level) X(av_malloc) X(av_packet_alloc)           \
  X(av_packet_free) X(av_packet_rescale_ts) X(av_strerror) X(av_write_trailer)                \
  X(avcodec_alloc_context3) X(avcodec_find_encoder) X(avcodec_find_encoder_by_name)           \
  X(avcodec_free_context) X(avcodec_open2) X(avcodec_parameters_from_context)                 \
  X(avcodec_receive_packet) X(avcodec_send_frame) X(avformat_alloc_output_context2)           \
  X(avformat_free_context) X(avformat_new_stream) X(avformat_write_header)                    \
  X(avio_alloc_context) X(avio_context_free) X(avio_flush) X(sws_freeContext)                 \
  X(sws_getContext) X(sws_scale)
// clang-format on

#define SWARMBOX_STRINGIFY_(x) #x
#define SWARMBOX_STRINGIFY(x) SWARMBOX_STRINGIFY_(x)

struct Libav {
#define SWARMBOX_LIBAV_POINTER(name) decltype(&::name) name = nullptr;
  SWARMBOX_LIBAV_FUNCTIONS(SWARMBOX_LIBAV_POINTER)
#undef SWARMBOX_LIBAV_POINTER
  std::string error;  ///< empty when every library and function was found
};

Libav load_libav() {
  Libav av;
  // Dependencies first; RTLD_GLOBAL so that each function is found by name in any of them.
  for (const char* library : {"libavutil.so." SWARMBOX_STRINGIFY(LIBAVUTIL_VERSION_MAJOR),
                              "libswscale.so." SWARMBOX_STRINGIFY(LIBSWSCALE_VERSION_MAJOR),
                              "libavcodec.so." SWARMBOX_STRINGIFY(LIBAVCODEC_VERSION_MAJOR),
                              "libavformat.so." SWARMBOX_STRINGIFY(LIBAVFORMAT_VERSION_MAJOR)}) {
    if (dlopen(library, RTLD_NOW | RTLD_GLOBAL) == nullptr) {
      const char* why = dlerror();
      av.error = std::string("render: cannot load ") + library + ", which this swarmbox was " +
                 "built against (" + (why ? why : "not found") +
                 "); install its package (Debian: libavcodec59 libavformat59 libswscale6, or " +
                 "the -dev packages), or write a GIF instead: --video FILE.gif";
      return av;
    }
  }
#define SWARMBOX_LIBAV_LOOKUP(name)                                               \
  av.name = reinterpret_cast<decltype(&::name)>(dlsym(RTLD_DEFAULT, #name));      \
  if (av.name == nullptr && av.error.empty())                                     \
    av.error = "render: the loaded libavcodec/libavformat has no function " #name \
               "; rebuild swarmbox against this system's libraries";
  SWARMBOX_LIBAV_FUNCTIONS(SWARMBOX_LIBAV_LOOKUP)
#undef SWARMBOX_LIBAV_LOOKUP
  return av;
}

/// The libraries, loaded on the first call (thread-safe, once).
const Libav& libav() {
  static const Libav loaded = load_libav();
  return loaded;
}

// From here on each call of a library function goes through its pointer (a macro does not
// expand its own name again).
#define av_d2q (libav().av_d2q)
#define av_dict_free (libav().av_dict_free)
#define av_dict_set (libav().av_dict_set)
#define av_frame_alloc (libav().av_frame_alloc)
#define av_frame_free (libav().av_frame_free)
#define av_frame_get_buffer (libav().av_frame_get_buffer)
#define av_frame_make_writable (libav().av_frame_make_writable)
#define av_free (libav().av_free)
#define av_freep (libav().av_freep)
#define av_interleaved_write_frame (libav().av_interleaved_write_frame)
#define av_log_set_level (libav().av_log_set_level)
#define av_malloc (libav().av_malloc)
#define av_packet_alloc (libav().av_packet_alloc)
#define av_packet_free (libav().av_packet_free)
#define av_packet_rescale_ts (libav().av_packet_rescale_ts)
#define av_strerror (libav().av_strerror)
#define av_write_trailer (libav().av_write_trailer)
#define avcodec_alloc_context3 (libav().avcodec_alloc_context3)
#define avcodec_find_encoder (libav().avcodec_find_encoder)
#define avcodec_find_encoder_by_name (libav().avcodec_find_encoder_by_name)
#define avcodec_free_context (libav().avcodec_free_context)
#define avcodec_open2 (libav().avcodec_open2)
#define avcodec_parameters_from_context (libav().avcodec_parameters_from_context)
#define avcodec_receive_packet (libav().avcodec_receive_packet)
#define avcodec_send_frame (libav().avcodec_send_frame)
#define avformat_alloc_output_context2 (libav().avformat_alloc_output_context2)
#define avformat_free_context (libav().avformat_free_context)
#define avformat_new_stream (libav().avformat_new_stream)
#define avformat_write_header (libav().avformat_write_header)
#define avio_alloc_context (libav().avio_alloc_context)
#define avio_context_free (libav().avio_context_free)
#define avio_flush (libav().avio_flush)
#define sws_freeContext (libav().sws_freeContext)
#define sws_getContext (libav().sws_getContext)
#define sws_scale (libav().sws_scale)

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

/// The MP4 in memory: a seekable file for libavformat's writer (the index is written last) and
/// for the reader of its faststart pass (which moves the index to the front).
struct MemoryFile {
  std::string bytes;
};

struct MemoryCursor {
  MemoryFile* file;
  std::int64_t at = 0;
};

int memory_read(void* opaque, std::uint8_t* buffer, int size) {
  auto* cursor = static_cast<MemoryCursor*>(opaque);
  const auto total = static_cast<std::int64_t>(cursor->file->bytes.size());
  const int n = static_cast<int>(std::clamp<std::int64_t>(total - cursor->at, 0, size));
  if (n == 0) return AVERROR_EOF;
  std::memcpy(buffer, cursor->file->bytes.data() + cursor->at, static_cast<std::size_t>(n));
  cursor->at += n;
  return n;
}

int memory_write(void* opaque, std::uint8_t* buffer, int size) {
  auto* cursor = static_cast<MemoryCursor*>(opaque);
  std::string& bytes = cursor->file->bytes;
  const auto end = static_cast<std::size_t>(cursor->at) + static_cast<std::size_t>(size);
  if (bytes.size() < end) bytes.resize(end);
  std::memcpy(bytes.data() + cursor->at, buffer, static_cast<std::size_t>(size));
  cursor->at += size;
  return size;
}

std::int64_t memory_seek(void* opaque, std::int64_t offset, int whence) {
  auto* cursor = static_cast<MemoryCursor*>(opaque);
  const auto total = static_cast<std::int64_t>(cursor->file->bytes.size());
  switch (whence & ~AVSEEK_FORCE) {
    case AVSEEK_SIZE:
      return total;
    case SEEK_SET:
      cursor->at = offset;
      break;
    case SEEK_CUR:
      cursor->at += offset;
      break;
    case SEEK_END:
      cursor->at = total + offset;
      break;
    default:
      return AVERROR(EINVAL);
  }
  return cursor->at;
}

/// An AVIOContext over `file` with its own cursor; freed by close_memory_io.
AVIOContext* open_memory_io(MemoryFile* file, bool write) {
  constexpr int kBuffer = 1 << 16;
  auto* buffer = static_cast<unsigned char*>(av_malloc(kBuffer));
  auto* cursor = new MemoryCursor{file};
  AVIOContext* io = avio_alloc_context(buffer, kBuffer, write ? 1 : 0, cursor, memory_read,
                                       write ? memory_write : nullptr, memory_seek);
  if (io == nullptr) {
    av_free(buffer);
    delete cursor;
  }
  return io;
}

void close_memory_io(AVIOContext*& io) {
  if (io == nullptr) return;
  avio_flush(io);
  delete static_cast<MemoryCursor*>(io->opaque);
  av_freep(&io->buffer);
  avio_context_free(&io);
}

class Mp4Writer final : public FrameSink {
 public:
  Mp4Writer(int width, int height, double fps) {
    if (!libav().error.empty()) throw RenderError(libav().error);
    av_log_set_level(AV_LOG_ERROR);  // no encoder chatter on the terminal
    const AVCodec* codec = find_h264_encoder();
    if (codec == nullptr) throw RenderError(mp4_unavailable());
    check(avformat_alloc_output_context2(&format_, nullptr, "mp4", nullptr), "no MP4 muxer");
    stream_ = avformat_new_stream(format_, nullptr);
    codec_ = avcodec_alloc_context3(codec);
    frame_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (stream_ == nullptr || codec_ == nullptr || frame_ == nullptr || packet_ == nullptr)
      throw RenderError("render: MP4 encoder: out of memory");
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
    // Into memory; the faststart pass re-opens "the file" for reading through io_open.
    format_->pb = open_memory_io(&file_, true);
    if (format_->pb == nullptr) throw RenderError("render: MP4 encoder: out of memory");
    format_->flags |= AVFMT_FLAG_CUSTOM_IO;
    format_->opaque = &file_;
    format_->io_open = [](AVFormatContext* s, AVIOContext** pb, const char*, int flags,
                          AVDictionary**) {
      *pb = open_memory_io(static_cast<MemoryFile*>(s->opaque), (flags & AVIO_FLAG_WRITE) != 0);
      return *pb != nullptr ? 0 : AVERROR(ENOMEM);
    };
    format_->io_close2 = [](AVFormatContext*, AVIOContext* pb) {
      close_memory_io(pb);
      return 0;
    };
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
    if (scaler_ == nullptr) throw RenderError("render: MP4 encoder: swscale");
  }

  ~Mp4Writer() override {
    sws_freeContext(scaler_);
    av_packet_free(&packet_);
    av_frame_free(&frame_);
    avcodec_free_context(&codec_);
    if (format_ != nullptr) {
      close_memory_io(format_->pb);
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

  std::string finish() override {
    encode(nullptr);
    check(av_write_trailer(format_), "cannot finish the MP4");
    close_memory_io(format_->pb);
    return std::move(file_.bytes);
  }

 private:
  static void check(int code, const std::string& what) {
    if (code < 0) throw RenderError("render: MP4 encoder: " + what + " (" + av_error(code) + ")");
  }

  void encode(AVFrame* frame) {
    check(avcodec_send_frame(codec_, frame), "H.264 encoder");
    for (;;) {
      const int got = avcodec_receive_packet(codec_, packet_);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got, "H.264 encoder");
      av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      check(av_interleaved_write_frame(format_, packet_), "cannot write a frame");
    }
  }

  MemoryFile file_;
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
  if (!libav().error.empty()) return libav().error;
  if (find_h264_encoder() != nullptr) return "";
  return "render: this system's libavcodec has no H.264 encoder (Debian's and Ubuntu's include "
         "libx264; Fedora's ffmpeg-free does not: use RPM Fusion's ffmpeg-libs), or write a GIF "
         "instead: --video FILE.gif";
}

std::unique_ptr<FrameSink> open_mp4(int width, int height, double fps) {
  return std::make_unique<Mp4Writer>(width, height, fps);
}

#else  // built without libavcodec

std::string mp4_unavailable() {
  return "render: this swarmbox was built without libavcodec/libavformat, so it cannot write "
         "MP4; install libavcodec-dev libavformat-dev libswscale-dev (Debian) and rebuild, or "
         "write a GIF instead: --video FILE.gif";
}

std::unique_ptr<FrameSink> open_mp4(int, int, double) {
  throw RenderError(mp4_unavailable());
}

#endif

}  // namespace swarmbox::render
