#include "kinonav/navigation/AnimatedGif.h"

#include "kinonav/common/AtomicFile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace kinonav {

namespace {
constexpr int kCubeLevels = 6;   // 216 colours
constexpr int kGreys = 40;       // indices 216..255
constexpr int kLevelStep = 51;   // 0, 51, ..., 255

void put16(std::vector<std::uint8_t>& out, int v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xff));
  out.push_back(static_cast<std::uint8_t>((v >> 8) & 0xff));
}

int greyLevel(int i) { return static_cast<int>(std::lround(i * 255.0 / (kGreys - 1))); }
}  // namespace

const std::vector<std::uint8_t>& AnimatedGif::palette() {
  static const std::vector<std::uint8_t> p = [] {
    std::vector<std::uint8_t> c;
    for (int r = 0; r < kCubeLevels; ++r)
      for (int g = 0; g < kCubeLevels; ++g)
        for (int b = 0; b < kCubeLevels; ++b) {
          c.push_back(static_cast<std::uint8_t>(r * kLevelStep));
          c.push_back(static_cast<std::uint8_t>(g * kLevelStep));
          c.push_back(static_cast<std::uint8_t>(b * kLevelStep));
        }
    for (int i = 0; i < kGreys; ++i)
      for (int k = 0; k < 3; ++k) c.push_back(static_cast<std::uint8_t>(greyLevel(i)));
    return c;
  }();
  return p;
}

std::uint8_t AnimatedGif::paletteIndex(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const int qr = (r + kLevelStep / 2) / kLevelStep, qg = (g + kLevelStep / 2) / kLevelStep,
            qb = (b + kLevelStep / 2) / kLevelStep;
  const int cr = qr * kLevelStep, cg = qg * kLevelStep, cb = qb * kLevelStep;
  const int cubeError = (r - cr) * (r - cr) + (g - cg) * (g - cg) + (b - cb) * (b - cb);
  // The nearest grey is the one nearest to the mean; the ramp's rounding may put it one step off.
  const int centre = static_cast<int>(std::lround((r + g + b) / 3.0 * (kGreys - 1) / 255.0));
  int greyError = 1 << 30, gi = 0;
  for (int i = std::max(0, centre - 1); i <= std::min(kGreys - 1, centre + 1); ++i) {
    const int gv = greyLevel(i);
    const int e = (r - gv) * (r - gv) + (g - gv) * (g - gv) + (b - gv) * (b - gv);
    if (e < greyError) greyError = e, gi = i;
  }
  if (greyError < cubeError) return static_cast<std::uint8_t>(216 + gi);
  return static_cast<std::uint8_t>((qr * kCubeLevels + qg) * kCubeLevels + qb);
}

std::vector<std::uint8_t> AnimatedGif::lzw(const std::vector<std::uint8_t>& indices) {
  constexpr int kMinCodeSize = 8, kClear = 256, kEnd = 257, kTableLimit = 4095;
  std::vector<std::uint8_t> out;
  std::uint32_t bitBuffer = 0;
  int bitCount = 0;
  int codeSize = kMinCodeSize + 1;
  int next = kEnd + 1;  // the code the next table entry gets
  // Writes a code, then widens as the decoder will: it widens once the table it rebuilds (one
  // entry behind this one) reaches 2^codeSize entries, i.e. after reading this very code.
  auto emit = [&](int code) {
    bitBuffer |= static_cast<std::uint32_t>(code) << bitCount;
    bitCount += codeSize;
    while (bitCount >= 8) {
      out.push_back(static_cast<std::uint8_t>(bitBuffer & 0xff));
      bitBuffer >>= 8;
      bitCount -= 8;
    }
    if (next >= (1 << codeSize) && codeSize < 12) ++codeSize;
  };
  std::unordered_map<std::uint32_t, int> table;  // (prefix << 8 | byte) -> code
  table.reserve(8192);
  emit(kClear);
  if (!indices.empty()) {
    int prefix = indices[0];
    for (std::size_t i = 1; i < indices.size(); ++i) {
      const std::uint8_t c = indices[i];
      const std::uint32_t key = (static_cast<std::uint32_t>(prefix) << 8) | c;
      const auto it = table.find(key);
      if (it != table.end()) {
        prefix = it->second;
        continue;
      }
      emit(prefix);
      if (next >= kTableLimit) {  // table full: start over
        emit(kClear);
        table.clear();
        next = kEnd + 1;
        codeSize = kMinCodeSize + 1;
      } else {
        table.emplace(key, next++);
      }
      prefix = c;
    }
    emit(prefix);
  }
  emit(kEnd);
  if (bitCount > 0) out.push_back(static_cast<std::uint8_t>(bitBuffer & 0xff));
  return out;
}

void AnimatedGif::header() {
  const char* sig = "GIF89a";
  out_.insert(out_.end(), sig, sig + 6);
  put16(out_, width_);
  put16(out_, height_);
  out_.push_back(0xF7);  // global colour table, 8 bits per channel, 256 entries
  out_.push_back(0);     // background colour
  out_.push_back(0);     // pixel aspect ratio
  const auto& p = palette();
  out_.insert(out_.end(), p.begin(), p.end());
  // NETSCAPE2.0: loop forever.
  const std::uint8_t loop[] = {0x21, 0xFF, 0x0B, 'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0',
                               0x03, 0x01, 0x00, 0x00, 0x00};
  out_.insert(out_.end(), loop, loop + sizeof loop);
}

void AnimatedGif::addFrame(const RgbImage& image, double delaySeconds) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw std::invalid_argument("AnimatedGif: malformed image");
  if (frames_ == 0) {
    width_ = image.width;
    height_ = image.height;
    header();
  } else if (image.width != width_ || image.height != height_) {
    throw std::invalid_argument("AnimatedGif: frame " + std::to_string(frames_) + " is " + std::to_string(image.width) +
                                "x" + std::to_string(image.height) + ", the animation " + std::to_string(width_) + "x" +
                                std::to_string(height_));
  }
  std::vector<std::uint8_t> indices(static_cast<std::size_t>(width_) * height_);
  for (std::size_t i = 0; i < indices.size(); ++i)
    indices[i] = paletteIndex(image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]);
  // The rectangle that changed (the whole picture for the first frame).
  int x0 = 0, y0 = 0, x1 = width_ - 1, y1 = height_ - 1;
  if (frames_ > 0) {
    x0 = width_;
    y0 = height_;
    x1 = y1 = -1;
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const std::size_t k = static_cast<std::size_t>(y) * width_ + x;
        if (indices[k] == previous_[k]) continue;
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
    if (x1 < 0) x0 = y0 = x1 = y1 = 0;  // nothing changed: a 1-pixel frame keeps the timing
  }
  const int delay = std::max(2, static_cast<int>(std::lround(delaySeconds * 100.0)));
  const std::uint8_t gce[] = {0x21, 0xF9, 0x04, 0x04 /* disposal: leave in place */, 0, 0, 0, 0};
  out_.insert(out_.end(), gce, gce + 4);
  put16(out_, delay);
  out_.push_back(0);  // transparent index (unused)
  out_.push_back(0);  // block terminator
  out_.push_back(0x2C);
  put16(out_, x0);
  put16(out_, y0);
  put16(out_, x1 - x0 + 1);
  put16(out_, y1 - y0 + 1);
  out_.push_back(0);  // no local colour table, not interlaced
  std::vector<std::uint8_t> sub;
  sub.reserve(static_cast<std::size_t>(x1 - x0 + 1) * (y1 - y0 + 1));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) sub.push_back(indices[static_cast<std::size_t>(y) * width_ + x]);
  const std::vector<std::uint8_t> data = lzw(sub);
  out_.push_back(8);  // LZW minimum code size
  for (std::size_t i = 0; i < data.size(); i += 255) {
    const std::size_t n = std::min<std::size_t>(255, data.size() - i);
    out_.push_back(static_cast<std::uint8_t>(n));
    out_.insert(out_.end(), data.begin() + static_cast<std::ptrdiff_t>(i), data.begin() + static_cast<std::ptrdiff_t>(i + n));
  }
  out_.push_back(0);
  previous_ = std::move(indices);
  ++frames_;
}

void AnimatedGif::save(const std::string& path) const {
  if (frames_ == 0) throw std::invalid_argument("AnimatedGif: no frames for " + path);
  std::string file(out_.begin(), out_.end());
  file.push_back(0x3B);  // trailer
  writeFileAtomically(path, file);
}

}  // namespace kinonav
