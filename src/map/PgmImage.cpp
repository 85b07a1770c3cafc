// PGM (netpbm graymap) decoding and encoding, binary P5 and plain P2.

#include "RasterImage.h"

#include "kinonav/common/InputError.h"
#include "kinonav/common/InputLimits.h"

#include <algorithm>
#include <cctype>

namespace kinonav::detail {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

// Reads the decimal tokens of a netpbm header or plain raster; '#' starts a comment that runs to
// the end of the line, anywhere whitespace may be.
class PgmTokenizer {
public:
  PgmTokenizer(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  std::size_t position() const { return pos_; }
  void setPosition(std::size_t p) { pos_ = p; }

  void skipSpaceAndComments() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (isSpace(c)) {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else {
        break;
      }
    }
  }

  /// Next unsigned decimal; \p what names it in messages ("header field 'width'", "pixel (row 3, column 4)").
  std::uint32_t next(const std::string& what) {
    skipSpaceAndComments();
    if (pos_ >= bytes_.size()) fail("header is truncated: " + what + " is missing (end of file)");
    const std::size_t start = pos_;
    std::uint64_t value = 0;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      value = value * 10 + static_cast<unsigned>(bytes_[pos_] - '0');
      if (value > 0xFFFFFFFFull) fail(what + ": number too large");
      ++pos_;
    }
    const bool endsWell = pos_ >= bytes_.size() || isSpace(bytes_[pos_]) || bytes_[pos_] == '#';
    if (pos_ == start || !endsWell) {
      std::size_t end = start;
      while (end < bytes_.size() && !isSpace(bytes_[end]) && end - start < 16) ++end;
      fail(what + ": expected an unsigned integer, got '" + printable(bytes_.substr(start, end - start)) + "'");
    }
    return static_cast<std::uint32_t>(value);
  }

  [[noreturn]] void fail(const std::string& problem) const { throw InputError(path_, "", "PGM " + problem); }

  static std::string printable(const std::string& s) {
    std::string out;
    for (const char c : s) {
      if (std::isprint(static_cast<unsigned char>(c))) {
        out += c;
      } else {
        static const char* hex = "0123456789abcdef";
        out += "\\x";
        out += hex[(static_cast<unsigned char>(c) >> 4) & 0xF];
        out += hex[static_cast<unsigned char>(c) & 0xF];
      }
    }
    return out;
  }

private:
  const std::string& bytes_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

std::string pixelName(std::size_t index, int width) {
  return "pixel (row " + std::to_string(index / width) + ", column " + std::to_string(index % width) + ")";
}

}  // namespace

RasterImage decodePgm(const std::string& bytes, const std::string& path) {
  PgmTokenizer tok(bytes, path);
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2'))
    tok.fail("magic: expected 'P5' (binary) or 'P2' (plain) graymap, got '" +
             PgmTokenizer::printable(bytes.substr(0, 2)) + "'");
  const bool binary = bytes[1] == '5';
  if (bytes.size() > 2 && !isSpace(bytes[2]) && bytes[2] != '#')
    tok.fail("magic: expected whitespace after '" + bytes.substr(0, 2) + "', got '" +
             PgmTokenizer::printable(bytes.substr(0, 3)) + "'");
  tok.setPosition(2);

  RasterImage img;
  const std::uint32_t width = tok.next("header field 'width'");
  const std::uint32_t height = tok.next("header field 'height'");
  const std::uint32_t maxval = tok.next("header field 'maxval'");
  if (width == 0) tok.fail("header field 'width': must be > 0, got 0");
  if (height == 0) tok.fail("header field 'height': must be > 0, got 0");
  if (maxval == 0) tok.fail("header field 'maxval': must be between 1 and 255, got 0");
  if (maxval > 255)
    tok.fail("header field 'maxval': " + std::to_string(maxval) +
             " is above 255 (16-bit PGM is not supported; save the map with 8 bits per pixel)");
  const std::uint64_t pixels = std::uint64_t(width) * height;
  // Before anything of the image's size is allocated (a header may claim 100 000 x 100 000).
  if (const std::string problem = mapCellBudgetProblem(width, height, "header: image"); !problem.empty())
    tok.fail(problem);
  img.width = static_cast<int>(width);
  img.height = static_cast<int>(height);
  img.channels = 1;
  img.maxval = maxval;

  if (binary) {
    // Exactly one whitespace byte separates maxval from the raster.
    std::size_t p = tok.position();
    if (p >= bytes.size()) tok.fail("pixel data is truncated: nothing after the header");
    ++p;
    const std::size_t available = bytes.size() - p;
    if (available < pixels)
      tok.fail("pixel data is truncated: expected " + std::to_string(pixels) + " bytes (" + std::to_string(width) +
               " x " + std::to_string(height) + "), got " + std::to_string(available));
    img.samples.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
      const auto v = static_cast<unsigned char>(bytes[p + i]);
      if (v > maxval)
        tok.fail(pixelName(i, img.width) + ": value " + std::to_string(v) + " exceeds maxval " + std::to_string(maxval));
      img.samples[i] = v;
    }
  } else {
    // Grow as values arrive, so a lying header cannot allocate more than the file holds.
    img.samples.reserve(std::min<std::uint64_t>(pixels, bytes.size() / 2 + 1));
    for (std::size_t i = 0; i < pixels; ++i) {
      tok.skipSpaceAndComments();
      if (tok.position() >= bytes.size())
        tok.fail("pixel data is truncated: expected " + std::to_string(pixels) + " values (" + std::to_string(width) +
                 " x " + std::to_string(height) + "), got " + std::to_string(i));
      const std::uint32_t v = tok.next(pixelName(i, img.width));
      if (v > maxval)
        tok.fail(pixelName(i, img.width) + ": value " + std::to_string(v) + " exceeds maxval " + std::to_string(maxval));
      img.samples.push_back(static_cast<std::uint16_t>(v));
    }
  }
  return img;
}

std::string encodePgm(int width, int height, const std::vector<std::uint8_t>& gray, const std::string& comment) {
  std::string out = "P5\n";
  if (!comment.empty()) out += "# " + comment + "\n";
  out += std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  out.append(reinterpret_cast<const char*>(gray.data()), gray.size());
  return out;
}

}  // namespace kinonav::detail
