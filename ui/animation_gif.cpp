// The animated GIF of ui/animation_encoder.h, through giflib.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cerrno>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <vector>

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include "core/output_file.h"
#include "ui/animation_encoder.h"

namespace fpi::ui {
namespace {

class GifEncoder final : public FrameEncoder {
 public:
  GifEncoder(const std::filesystem::path& file, QSize size, int fps, const QImage& paletteSource,
             const std::vector<QRgb>& exact)
      : file_(file), size_(size), fps_(fps) {
    buildPalette(paletteSource, exact);
    int error = 0;
    // Opened here rather than by EGifOpenFileName, which makes the file 0600: the
    // animation gets the permissions of every other output (0666 less the umask).
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) throw OutputError("cannot write '" + file.string() + "': " + std::strerror(errno));
    gif_ = EGifOpenFileHandle(fd, &error);  // closes fd when it fails or the file is closed
    if (!gif_) fail(error);
    EGifSetGifVersion(gif_, /*gif89=*/true);
    ColorMapObject* map = GifMakeMapObject(256, colours_.data());
    if (!map) fail(E_GIF_ERR_NOT_ENOUGH_MEM);
    const int put = EGifPutScreenDesc(gif_, size.width(), size.height(), 8, 0, map);
    GifFreeMapObject(map);
    if (put == GIF_ERROR) fail(gif_->Error);
    // Loop forever: the application extension NETSCAPE2.0, sub-block 1, count 0.
    static const char kNetscape[] = "NETSCAPE2.0";
    const unsigned char loop[3] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 11, kNetscape) == GIF_ERROR || EGifPutExtensionBlock(gif_, 3, loop) == GIF_ERROR ||
        EGifPutExtensionTrailer(gif_) == GIF_ERROR)
      fail(gif_->Error);
    line_.resize(static_cast<std::size_t>(size.width()));
  }

  ~GifEncoder() override {
    if (gif_) EGifCloseFile(gif_, nullptr);
  }

  void add(const QImage& frame) override {
    const QImage image = frame.convertToFormat(QImage::Format_RGB32);
    if (image.size() != size_) throw OutputError("cannot write '" + file_.string() + "': a frame of another size");
    const int delay = static_cast<int>(std::lround(100.0 * static_cast<double>(count_ + 1) / fps_) -
                                       std::lround(100.0 * static_cast<double>(count_) / fps_));
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.UserInputFlag = false;
    gcb.DelayTime = delay;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType ext[4];
    const auto n = EGifGCBToExtension(&gcb, ext);
    if (EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(n), ext) == GIF_ERROR ||
        EGifPutImageDesc(gif_, 0, 0, size_.width(), size_.height(), false, nullptr) == GIF_ERROR)
      fail(gif_->Error);
    for (int y = 0; y < size_.height(); ++y) {
      const auto* px = reinterpret_cast<const QRgb*>(image.constScanLine(y));
      for (int x = 0; x < size_.width(); ++x) line_[static_cast<std::size_t>(x)] = indexOf(px[x]);
      if (EGifPutLine(gif_, line_.data(), size_.width()) == GIF_ERROR) fail(gif_->Error);
    }
    ++count_;
  }

  void finish() override {
    int error = 0;
    GifFileType* gif = gif_;
    gif_ = nullptr;
    if (EGifCloseFile(gif, &error) == GIF_ERROR) fail(error);
  }

 private:
  [[noreturn]] void fail(int error) {
    const char* why = GifErrorString(error);
    throw OutputError("cannot write '" + file_.string() + "': " + (why ? why : "GIF error"));
  }

  // giflib's median cut over the whole run; the exact colours replace their nearest
  // entries.
  void buildPalette(const QImage& source, const std::vector<QRgb>& exact) {
    const QImage image = source.convertToFormat(QImage::Format_RGB32);
    const auto pixels = static_cast<std::size_t>(image.width()) * static_cast<std::size_t>(image.height());
    std::vector<GifByteType> r(pixels), g(pixels), b(pixels), out(pixels);
    std::size_t i = 0;
    for (int y = 0; y < image.height(); ++y) {
      const auto* px = reinterpret_cast<const QRgb*>(image.constScanLine(y));
      for (int x = 0; x < image.width(); ++x, ++i) {
        r[i] = static_cast<GifByteType>(qRed(px[x]));
        g[i] = static_cast<GifByteType>(qGreen(px[x]));
        b[i] = static_cast<GifByteType>(qBlue(px[x]));
      }
    }
    int count = 256;
    std::array<GifColorType, 256> map{};
    if (pixels == 0 || GifQuantizeBuffer(static_cast<unsigned>(image.width()), static_cast<unsigned>(image.height()),
                                         &count, r.data(), g.data(), b.data(), out.data(), map.data()) == GIF_ERROR)
      count = 0;
    for (int k = count; k < 256; ++k) map[static_cast<std::size_t>(k)] = GifColorType{128, 128, 128};
    colours_ = map;
    for (QRgb c : exact)
      if (pinned_.size() < colours_.size()) pin(c);
  }

  void pin(QRgb colour) {
    const auto k = nearestUnpinned(colour);
    colours_[k] = GifColorType{static_cast<GifByteType>(qRed(colour)), static_cast<GifByteType>(qGreen(colour)),
                               static_cast<GifByteType>(qBlue(colour))};
    pinned_.push_back(k);
  }

  std::size_t nearestUnpinned(QRgb colour) const {
    std::size_t best = 0;
    long bestDistance = std::numeric_limits<long>::max();
    for (std::size_t k = 0; k < colours_.size(); ++k) {
      if (std::find(pinned_.begin(), pinned_.end(), k) != pinned_.end()) continue;
      const long dr = qRed(colour) - colours_[k].Red, dg = qGreen(colour) - colours_[k].Green,
                 db = qBlue(colour) - colours_[k].Blue;
      const long d = 3 * dr * dr + 4 * dg * dg + 2 * db * db;  // weighted as the eye sees
      if (d < bestDistance) bestDistance = d, best = k;
    }
    return best;
  }

  GifPixelType indexOf(QRgb colour) {
    colour &= 0xFFFFFFu;
    if (colour == lastColour_) return lastIndex_;
    auto it = cache_.find(colour);
    if (it == cache_.end()) {
      std::size_t best = 0;
      long bestDistance = std::numeric_limits<long>::max();
      for (std::size_t k = 0; k < colours_.size(); ++k) {
        const long dr = qRed(colour) - colours_[k].Red, dg = qGreen(colour) - colours_[k].Green,
                   db = qBlue(colour) - colours_[k].Blue;
        const long d = 3 * dr * dr + 4 * dg * dg + 2 * db * db;
        if (d < bestDistance) bestDistance = d, best = k;
      }
      it = cache_.emplace(colour, static_cast<GifPixelType>(best)).first;
    }
    lastColour_ = colour;
    lastIndex_ = it->second;
    return it->second;
  }

  std::filesystem::path file_;
  QSize size_;
  int fps_;
  GifFileType* gif_ = nullptr;
  std::array<GifColorType, 256> colours_{};
  std::vector<std::size_t> pinned_;
  std::unordered_map<QRgb, GifPixelType> cache_;  // the nearest palette entry of each colour met
  QRgb lastColour_ = 0xFF000000u;                 // no colour (the alpha bits are masked off)
  GifPixelType lastIndex_ = 0;
  std::vector<GifPixelType> line_;
  std::int64_t count_ = 0;
};

}  // namespace

std::unique_ptr<FrameEncoder> openGifEncoder(const std::filesystem::path& file, QSize size, int fps,
                                             const QImage& paletteSource, const std::vector<QRgb>& exact) {
  return std::make_unique<GifEncoder>(file, size, fps, paletteSource, exact);
}

}  // namespace fpi::ui
