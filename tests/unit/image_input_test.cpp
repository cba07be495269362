// Inputs are read by the reader their content names, whatever they are called: a photo or a
// map whose name ends like a film's ("frame_Qt", "shot.avi"), and standard input's buffer,
// whose name ends in the extension of what it holds (core/image_input.hpp says why: the
// flaky Corpus.StandardInput).
#include "batch/batch.hpp"
#include "core/image_input.hpp"
#include "mapsource/map_source.hpp"
#include "segment/photo.hpp"
#include "support/test_support.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <vector>

namespace vitrail {
namespace {

namespace OIIO = OIIO_NAMESPACE;

const SniffedFormat* sniff(const std::string& head) {
  return sniff_image_format(reinterpret_cast<const unsigned char*>(head.data()), head.size());
}

TEST(SniffImageFormat, EveryFormatVitrailReadsIsKnownByItsFirstBytes) {
  const struct {
    std::string head;
    const char* reader;
  } cases[] = {{std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), "png"},
               {std::string("\xff\xd8\xff\xe0\0\x10JFIF", 10), "jpeg"},
               {std::string("v/1\x01\x02\0\0\0", 8), "openexr"},
               {std::string("II*\0\x08\0\0\0", 8), "tiff"},
               {std::string("MM\0*\0\0\0\x08", 8), "tiff"},
               {std::string("II+\0\x08\0\0\0", 8), "tiff"},
               {std::string("RIFF\x24\x01\0\0WEBPVP8 ", 16), "webp"},
               {"GIF89a\x10\0", "gif"},
               {"#?RADIANCE\n", "hdr"},
               {"BM\x36\x30\0\0", "bmp"},
               {"P6\n4 4\n255\n", "pnm"},
               {"P3 # comment", "pnm"}};
  for (const auto& c : cases) {
    const SniffedFormat* f = sniff(c.head);
    ASSERT_NE(f, nullptr) << c.reader;
    EXPECT_STREQ(f->oiio_name, c.reader);
    // The suffix names the same reader in OpenImageIO.
    const std::string list = OIIO::get_string_attribute("extension_list");
    const std::string entry = std::string(c.reader) + ":";
    const auto at = list.find(entry);
    ASSERT_NE(at, std::string::npos) << c.reader << " is not one of OpenImageIO's readers";
    const std::string exts = "," + list.substr(at + entry.size(), list.find(';', at) - at - entry.size()) + ",";
    EXPECT_NE(exts.find("," + std::string(f->suffix + 1) + ","), std::string::npos) << f->suffix << " is not a " << c.reader << " extension";
  }
}

TEST(SniffImageFormat, WhatItCannotPlaceIsLeftToOpenImageIO) {
  for (const std::string& head : {std::string(), std::string("\x89PN"), std::string("RIFF\x24\x01\0\0AVI LIST", 16),
                                  std::string("P7\n"), std::string("Px"), std::string("hello, world"), std::string("\xff\xd8")})
    EXPECT_EQ(sniff(head), nullptr) << head;
  EXPECT_STREQ(buffered_input_suffix(reinterpret_cast<const unsigned char*>("plain text"), 10), ".stdin");
  EXPECT_STREQ(buffered_input_suffix(reinterpret_cast<const unsigned char*>("\x89PNG\r\n\x1a\n"), 8), ".png");
}

void write_rgb(const std::string& path, const char* format, int W, int H) {
  OIIO::ImageSpec spec(W, H, 3, OIIO::TypeDesc::UINT8);
  std::vector<unsigned char> px(static_cast<std::size_t>(W) * H * 3);
  unsigned state = 12345; // noise, so that a PNG of it does not compress
  for (auto& v : px) v = static_cast<unsigned char>((state = state * 1103515245u + 12345u) >> 23);
  auto out = OIIO::ImageOutput::create(format);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(path, spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
  ASSERT_TRUE(out->close());
}

// Before the content was looked at, each of these names sent the file to OpenImageIO's FFmpeg
// reader, which opened it as a film and could not decode it.
TEST(OpenImageInput, APhotoNamedLikeAFilmIsReadAsWhatItHolds) {
  test::TempDir dir;
  for (const char* name : {"frame_Qt", "photo-3g2", "shot.avi", "still.MOV"})
    for (const char* format : {"png", "jpeg", "tiff"}) {
      const std::string path = dir.file(std::string(format) + "-" + name);
      write_rgb(path, format, 24, 16);
      std::string why;
      auto in = open_image_input(path, OIIO::ImageSpec(), why);
      ASSERT_TRUE(in) << path << ": " << why;
      EXPECT_STREQ(in->format_name(), format) << path;
      in.reset();
      const Result<Photo> photo = read_photo(path, PhotoLimits{});
      ASSERT_TRUE(photo.ok()) << path << ": " << photo.error().message;
      EXPECT_EQ(photo->width, 24);
      EXPECT_EQ(photo->height, 16);
    }
}

TEST(OpenImageInput, AMisnamedFileIsReadByItsContentAndAnUnknownOneIsStillRefused) {
  test::TempDir dir;
  const std::string jpeg_as_png = dir.file("really-a-jpeg.png");
  write_rgb(jpeg_as_png, "jpeg", 8, 8);
  std::string why;
  auto in = open_image_input(jpeg_as_png, OIIO::ImageSpec(), why);
  ASSERT_TRUE(in) << why;
  EXPECT_STREQ(in->format_name(), "jpeg");
  // A damaged PNG named like a film: the PNG reader's complaint, and no exception (the film
  // reader threw std::length_error on it).
  for (const char* name : {"broken-Qt", "broken.mov"}) {
    const std::string broken = dir.file(name);
    test::write_file(broken, std::string("\x89PNG\r\n\x1a\n", 8) + "not a chunk");
    EXPECT_FALSE(open_image_input(broken, OIIO::ImageSpec(), why));
    EXPECT_NE(why.find("invalid chunk type"), std::string::npos) << why;
    const Result<Photo> photo = read_photo(broken, PhotoLimits{});
    ASSERT_FALSE(photo.ok());
    EXPECT_NE(photo.error().message.find("cannot read: "), std::string::npos) << photo.error().message;
  }
  const std::string text = dir.file("notes");
  test::write_file(text, "plain text, not an image\n");
  EXPECT_FALSE(open_image_input(text, OIIO::ImageSpec(), why));
  EXPECT_EQ(why, "not an image format that OpenImageIO can read");
  EXPECT_EQ(OIIO::geterror(), "") << "a reader's error was left for someone else to report";
}

// OpenImageIO's DPX reader believes the header's sizes: a 5.6 KB file claiming 1.6 GB of
// headers made it allocate 1.7 GB (tests/fuzz, 2026-12-22).  The real header passes; the
// same file claiming more than it holds is not given to that reader, named or not.
TEST(OpenImageInput, ADpxHeaderClaimingMoreThanTheFileIsNotBelieved) {
  test::TempDir dir;
  const std::string good = dir.file("scan.dpx");
  OIIO::ImageSpec spec(3, 2, 3, OIIO::TypeDesc::UINT16);
  {
    auto out = OIIO::ImageOutput::create(good);
    ASSERT_TRUE(out && out->open(good, spec));
    std::vector<std::uint16_t> px(3 * 2 * 3, 30000);
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, px.data()));
    out->close();
  }
  const std::string bytes = test::read_file(good);
  const auto* head = reinterpret_cast<const unsigned char*>(bytes.data());
  EXPECT_EQ(dpx_header_fault(head, bytes.size(), bytes.size()), "");
  std::string why;
  {
    auto in = open_image_input(good, OIIO::ImageSpec(), why);
    ASSERT_TRUE(in) << why;
    EXPECT_STREQ(in->format_name(), "dpx");
  }
  std::string damaged = bytes;
  const bool big = damaged.compare(0, 4, "SDPX") == 0;
  const unsigned char claim[4] = {0x20, 0x20, 0x20, 0x60}; // 1.6 GB, either byte order
  for (int k = 0; k < 4; ++k) damaged[32 + k] = static_cast<char>(claim[big ? 3 - k : k]);
  const auto* bad = reinterpret_cast<const unsigned char*>(damaged.data());
  EXPECT_NE(dpx_header_fault(bad, damaged.size(), damaged.size()).find("more than the file's"), std::string::npos);
  for (const char* name : {"damaged.dpx", "damaged"}) {
    const std::string path = dir.file(name);
    test::write_file(path, damaged);
    EXPECT_FALSE(open_image_input(path, OIIO::ImageSpec(), why)) << name;
    EXPECT_NE(why.find("a damaged DPX header"), std::string::npos) << name << ": " << why;
  }
  // An image offset past the end is as damaged.
  damaged = bytes;
  for (int k = 0; k < 4; ++k) damaged[4 + k] = static_cast<char>(0x7f);
  EXPECT_NE(dpx_header_fault(reinterpret_cast<const unsigned char*>(damaged.data()), damaged.size(), damaged.size())
                .find("beyond the file's"),
            std::string::npos);
}

// Standard input is buffered under a name that ends in its format's extension.
class StdinFrom {
public:
  explicit StdinFrom(const std::string& path) : saved_(::dup(STDIN_FILENO)) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    ::dup2(fd, STDIN_FILENO);
    ::close(fd);
  }
  ~StdinFrom() {
    ::dup2(saved_, STDIN_FILENO);
    ::close(saved_);
  }

private:
  int saved_;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

TEST(StandardInputBuffer, IsNamedByWhatItHoldsAndReadsBack) {
  test::TempDir dir;
  const std::string png = dir.file("in.png");
  write_rgb(png, "png", 300, 200); // larger than the first block read (64 KiB)
  ASSERT_GT(test::read_file(png).size(), std::size_t(1) << 16);
  {
    StdinFrom redirect(png);
    Result<StdinFile> in = StdinFile::read_all(std::size_t(1) << 30);
    ASSERT_TRUE(in.ok()) << in.error().message;
    EXPECT_TRUE(ends_with(in->path(), ".png")) << in->path();
    EXPECT_EQ(test::read_file(in->path()), test::read_file(png));
    const Result<Photo> photo = read_photo(in->path(), PhotoLimits{});
    ASSERT_TRUE(photo.ok()) << photo.error().message;
    EXPECT_EQ(photo->width, 300);
  }
  const std::string text = dir.file("in.txt");
  test::write_file(text, "not an image");
  {
    StdinFrom redirect(text);
    Result<StdinFile> in = StdinFile::read_all(std::size_t(1) << 30);
    ASSERT_TRUE(in.ok());
    EXPECT_TRUE(ends_with(in->path(), ".stdin")) << in->path();
  }
  {
    StdinFrom redirect(png);
    Result<StdinFile> in = StdinFile::read_all(1000);
    ASSERT_FALSE(in.ok());
    EXPECT_NE(in.error().message.find("is larger than"), std::string::npos) << in.error().message;
  }
  const std::string empty = dir.file("empty");
  test::write_file(empty, "");
  {
    StdinFrom redirect(empty);
    Result<StdinFile> in = StdinFile::read_all(1000);
    ASSERT_FALSE(in.ok());
    EXPECT_NE(in.error().message.find("is empty (0 bytes)"), std::string::npos);
  }
}

} // namespace
} // namespace vitrail
