#pragma once
// The file formats of ui/animation.h: frames in, an animated GIF (giflib) or an MP4
// video (FFmpeg's libavformat, libavcodec, libswscale) out.

#include <filesystem>
#include <memory>
#include <vector>

#include <QImage>
#include <QSize>
#include <QString>

namespace fpi::ui {

class FrameEncoder {
 public:
  virtual ~FrameEncoder() = default;
  // Frames in order, of the size given when opening, any QImage format.
  virtual void add(const QImage& frame) = 0;
  // Ends the file; it is complete when this returns.
  virtual void finish() = 0;
};

// Both throw OutputError naming `file` on failure; a FrameEncoder's add and finish too.
// The GIF's palette: the 256 colours giflib's median cut picks from `paletteSource` (the
// whole run, which holds every colour the frames draw), with `exact` (white, black, the
// curves' and the grid's colours) replacing their nearest entries so that they stay exact; it
// loops forever (NETSCAPE2.0), frame k lasting round(100 (k + 1) / fps) − round(100 k / fps)
// centiseconds.
std::unique_ptr<FrameEncoder> openGifEncoder(const std::filesystem::path& file, QSize size, int fps,
                                             const QImage& paletteSource, const std::vector<QRgb>& exact);
// H.264 (libx264, or another H.264 encoder) when libavcodec has one, else MPEG-4 part 2;
// yuv420p, `fps` frames a second. Throws when built without FFmpeg.
std::unique_ptr<FrameEncoder> openMp4Encoder(const std::filesystem::path& file, QSize size, int fps);

bool haveMp4Encoder();
QString mp4Encoder();

}  // namespace fpi::ui
