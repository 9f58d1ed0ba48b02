#pragma once
// Reading an animated GIF back with giflib's decoder (DGifSlurp), for the tests of the
// animations: its frames as images, their delays and whether it loops.

#include <cstring>
#include <string>
#include <vector>

#include <QImage>

#include <gif_lib.h>

namespace fpi::test {

struct DecodedGif {
  bool ok = false;
  std::string error;
  int width = 0, height = 0;
  bool loops = false;          // a NETSCAPE2.0 application extension with loop count 0
  std::vector<QImage> frames;  // each frame composed onto the previous (disposal "do not")
  std::vector<int> delaysCs;   // per frame, from its graphics control block
  int paletteSize = 0;         // of the global colour map
};

inline DecodedGif readGif(const std::string& path) {
  DecodedGif out;
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  if (!gif) {
    out.error = GifErrorString(error) ? GifErrorString(error) : "cannot open";
    return out;
  }
  if (DGifSlurp(gif) == GIF_ERROR) {
    out.error = GifErrorString(gif->Error) ? GifErrorString(gif->Error) : "cannot decode";
    DGifCloseFile(gif, nullptr);
    return out;
  }
  out.width = gif->SWidth;
  out.height = gif->SHeight;
  out.paletteSize = gif->SColorMap ? gif->SColorMap->ColorCount : 0;
  QImage canvas(out.width, out.height, QImage::Format_RGB32);
  canvas.fill(Qt::black);
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& image = gif->SavedImages[i];
    for (int e = 0; e + 1 < image.ExtensionBlockCount; ++e) {  // the loop extension rides on frame 0
      const ExtensionBlock& b = image.ExtensionBlocks[e];
      const ExtensionBlock& next = image.ExtensionBlocks[e + 1];
      if (b.Function == APPLICATION_EXT_FUNC_CODE && b.ByteCount == 11 &&
          std::memcmp(b.Bytes, "NETSCAPE2.0", 11) == 0 && next.ByteCount == 3 && next.Bytes[0] == 1 &&
          next.Bytes[1] == 0 && next.Bytes[2] == 0)
        out.loops = true;
    }
    GraphicsControlBlock gcb{};
    out.delaysCs.push_back(DGifSavedExtensionToGCB(gif, i, &gcb) == GIF_OK ? gcb.DelayTime : -1);
    const ColorMapObject* map = image.ImageDesc.ColorMap ? image.ImageDesc.ColorMap : gif->SColorMap;
    const GifImageDesc& d = image.ImageDesc;
    for (int y = 0; y < d.Height; ++y)
      for (int x = 0; x < d.Width; ++x) {
        const GifColorType c = map->Colors[image.RasterBits[y * d.Width + x]];
        canvas.setPixel(d.Left + x, d.Top + y, qRgb(c.Red, c.Green, c.Blue));
      }
    out.frames.push_back(canvas.copy());
  }
  DGifCloseFile(gif, nullptr);
  out.ok = true;
  return out;
}

}  // namespace fpi::test
