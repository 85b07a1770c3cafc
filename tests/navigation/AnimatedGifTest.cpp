// The GIF encoder against an independent decoder written here from the GIF89a specification.

#include "kinonav/navigation/AnimatedGif.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

using namespace kinonav;

namespace {

std::vector<std::uint8_t> lzwDecode(const std::vector<std::uint8_t>& data, int minCodeSize) {
  const int clear = 1 << minCodeSize, end = clear + 1;
  std::vector<std::vector<std::uint8_t>> dict;
  auto reset = [&] {
    dict.clear();
    for (int i = 0; i < clear; ++i) dict.push_back({static_cast<std::uint8_t>(i)});
    dict.push_back({});
    dict.push_back({});
  };
  reset();
  int codeSize = minCodeSize + 1, prev = -1;
  std::size_t bitPos = 0;
  std::vector<std::uint8_t> out;
  while (true) {
    if (bitPos + codeSize > data.size() * 8) throw std::runtime_error("LZW data ended without an end code");
    int code = 0;
    for (int b = 0; b < codeSize; ++b, ++bitPos) code |= ((data[bitPos / 8] >> (bitPos % 8)) & 1) << b;
    if (code == clear) {
      reset();
      codeSize = minCodeSize + 1;
      prev = -1;
      continue;
    }
    if (code == end) break;
    std::vector<std::uint8_t> entry;
    if (prev < 0) {
      entry = dict.at(code);
    } else {
      if (code < static_cast<int>(dict.size())) {
        entry = dict[code];
      } else if (code == static_cast<int>(dict.size())) {
        entry = dict[prev];
        entry.push_back(dict[prev][0]);
      } else {
        throw std::runtime_error("LZW code beyond the table");
      }
      if (dict.size() < 4096) {
        std::vector<std::uint8_t> added = dict[prev];
        added.push_back(entry[0]);
        dict.push_back(added);
      }
      if (static_cast<int>(dict.size()) == (1 << codeSize) && codeSize < 12) ++codeSize;
    }
    out.insert(out.end(), entry.begin(), entry.end());
    prev = code;
  }
  return out;
}

struct Decoded {
  int width = 0, height = 0;
  std::vector<std::vector<std::uint8_t>> frames;  // composited palette indices
  std::vector<int> delays;
  bool loops = false;
};

Decoded decodeGif(const std::vector<std::uint8_t>& f) {
  Decoded d;
  auto u16 = [&](std::size_t i) { return f.at(i) | (f.at(i + 1) << 8); };
  if (std::string(f.begin(), f.begin() + 6) != "GIF89a") throw std::runtime_error("not GIF89a");
  d.width = u16(6);
  d.height = u16(8);
  std::size_t p = 13;
  if (f[10] & 0x80) p += 3 * (1 << ((f[10] & 7) + 1));
  std::vector<std::uint8_t> canvas(static_cast<std::size_t>(d.width) * d.height, 0);
  int delay = 0;
  while (true) {
    const std::uint8_t b = f.at(p++);
    if (b == 0x3B) break;
    if (b == 0x21) {
      const std::uint8_t label = f.at(p++);
      if (label == 0xFF && f.at(p) == 11 && std::string(f.begin() + p + 1, f.begin() + p + 12) == "NETSCAPE2.0") d.loops = true;
      if (label == 0xF9) delay = u16(p + 2);
      while (f.at(p) != 0) p += f[p] + 1;
      ++p;
    } else if (b == 0x2C) {
      const int x0 = u16(p), y0 = u16(p + 2), w = u16(p + 4), h = u16(p + 6);
      p += 9;
      const int minCode = f.at(p++);
      std::vector<std::uint8_t> data;
      while (f.at(p) != 0) {
        data.insert(data.end(), f.begin() + p + 1, f.begin() + p + 1 + f[p]);
        p += f[p] + 1;
      }
      ++p;
      const auto pixels = lzwDecode(data, minCode);
      if (pixels.size() != static_cast<std::size_t>(w) * h) throw std::runtime_error("pixel count mismatch");
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) canvas[static_cast<std::size_t>(y0 + y) * d.width + x0 + x] = pixels[y * w + x];
      d.frames.push_back(canvas);
      d.delays.push_back(delay);
    } else {
      throw std::runtime_error("unexpected block");
    }
  }
  return d;
}

RgbImage randomImage(std::mt19937& rng, int w, int h, int colours) {
  RgbImage im;
  im.width = w;
  im.height = h;
  std::uniform_int_distribution<int> u(0, colours - 1), c(0, 255);
  std::vector<std::array<std::uint8_t, 3>> pal;
  for (int i = 0; i < colours; ++i)
    pal.push_back({static_cast<std::uint8_t>(c(rng)), static_cast<std::uint8_t>(c(rng)), static_cast<std::uint8_t>(c(rng))});
  for (int i = 0; i < w * h; ++i) {
    const auto& q = pal[u(rng)];
    im.rgb.insert(im.rgb.end(), q.begin(), q.end());
  }
  return im;
}

std::vector<std::uint8_t> quantised(const RgbImage& im) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < im.rgb.size(); i += 3) out.push_back(AnimatedGif::paletteIndex(im.rgb[i], im.rgb[i + 1], im.rgb[i + 2]));
  return out;
}

}  // namespace

TEST(AnimatedGif, PaletteIsNearestColour) {
  const auto& pal = AnimatedGif::palette();
  ASSERT_EQ(pal.size(), 768u);
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> c(0, 255);
  for (int trial = 0; trial < 3000; ++trial) {
    const int r = c(rng), g = c(rng), b = c(rng);
    int best = 1 << 30;
    for (int i = 0; i < 256; ++i) {
      const int dr = r - pal[3 * i], dg = g - pal[3 * i + 1], db = b - pal[3 * i + 2];
      best = std::min(best, dr * dr + dg * dg + db * db);
    }
    const int k = AnimatedGif::paletteIndex(r, g, b);
    const int dr = r - pal[3 * k], dg = g - pal[3 * k + 1], db = b - pal[3 * k + 2];
    EXPECT_EQ(dr * dr + dg * dg + db * db, best) << r << "," << g << "," << b;
  }
  for (int v : {0, 255, 205, 128}) {  // white and black exact, greys close
    const int k = AnimatedGif::paletteIndex(v, v, v);
    EXPECT_NEAR(pal[3 * k], v, (v == 0 || v == 255) ? 0 : 3);
  }
}

TEST(AnimatedGif, LzwRoundTripsThroughIndependentDecoder) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 40; ++trial) {
    std::uniform_int_distribution<int> len(0, trial < 30 ? 3000 : 200000), alphabet(1, 256);
    const int n = len(rng), a = alphabet(rng);
    std::uniform_int_distribution<int> sym(0, a - 1);
    std::vector<std::uint8_t> in(n);
    for (auto& v : in) v = static_cast<std::uint8_t>(sym(rng));
    EXPECT_EQ(lzwDecode(AnimatedGif::lzw(in), 8), in) << "trial " << trial << " n " << n << " alphabet " << a;
  }
  // Lengths around the code-width boundaries (255/256 codes, full table).
  for (int n : {1, 2, 254, 255, 256, 257, 511, 512, 513, 4094, 4095, 4096, 8000}) {
    std::vector<std::uint8_t> in(n);
    for (int i = 0; i < n; ++i) in[i] = static_cast<std::uint8_t>((i * 7919) % 251);
    EXPECT_EQ(lzwDecode(AnimatedGif::lzw(in), 8), in) << n;
  }
}

TEST(AnimatedGif, FramesCompositeToTheInputs) {
  std::mt19937 rng(3);
  AnimatedGif gif;
  std::vector<RgbImage> inputs;
  RgbImage base = randomImage(rng, 61, 37, 12);
  for (int k = 0; k < 5; ++k) {
    RgbImage im = base;
    // Change a small patch each frame (and nothing at k = 3).
    if (k != 3)
      for (int y = 5 + k; y < 12 + k; ++y)
        for (int x = 10 + 3 * k; x < 20 + 3 * k; ++x)
          for (int c = 0; c < 3; ++c) im.rgb[3 * (y * 61 + x) + c] = static_cast<std::uint8_t>(40 * k + c);
    gif.addFrame(im, 0.25);
    inputs.push_back(im);
    base = im;
  }
  RgbImage wrong = base;
  wrong.width = 60;
  EXPECT_THROW(gif.addFrame(wrong, 0.1), std::invalid_argument);
  std::vector<std::uint8_t> file = gif.bytes();
  file.push_back(0x3B);
  const Decoded d = decodeGif(file);
  EXPECT_EQ(d.width, 61);
  EXPECT_EQ(d.height, 37);
  EXPECT_TRUE(d.loops);
  ASSERT_EQ(d.frames.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(d.frames[k], quantised(inputs[k])) << "frame " << k;
    EXPECT_EQ(d.delays[k], 25);
  }
  // Later frames store only their changed rectangle: the file is far smaller than 5 full frames.
  AnimatedGif single;
  single.addFrame(inputs[0], 0.25);
  EXPECT_LT(gif.bytes().size(), single.bytes().size() + 4 * 600);
}
