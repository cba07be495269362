#include "output/write_output.hpp"

#include "core/atomic_file.hpp"
#include "core/quiet_stderr.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <unistd.h>

namespace vitrail {

namespace OIIO = OIIO_NAMESPACE;

namespace {

OIIO::TypeDesc type_of(SampleType t) {
  switch (t) {
  case SampleType::u8: return OIIO::TypeDesc::UINT8;
  case SampleType::u16: return OIIO::TypeDesc::UINT16;
  case SampleType::f16: return OIIO::TypeDesc::HALF;
  case SampleType::f32: return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::UINT8;
}

OIIO::ImageSpec make_spec(const EncodedImage& img, const WriteOptions& o) {
  OIIO::ImageSpec spec(img.width, img.height, 3, type_of(img.sample));
  if (o.format.name == "jpg" || o.format.name == "webp") {
    spec.attribute("Compression", o.format.oiio_name + ":" + std::to_string(o.quality));
    spec.attribute("CompressionQuality", o.quality);
  }
  // zlib level 1: a 12-megapixel PNG encodes ~4x faster than at the default level 6, for
  // files ~15% larger (the encode dominated `render` on large photos).
  if (o.format.name == "png") spec.attribute("png:compressionLevel", 1);
  if (o.format.name == "exr") spec.attribute("compression", "zip");
  if (o.format.name == "tif") spec.attribute("compression", "zip");
  if (!o.format.is_float()) spec.attribute("oiio:ColorSpace", "sRGB");
  else spec.attribute("oiio:ColorSpace", "Linear");
  for (const auto& [k, v] : o.metadata) spec.attribute(k, v);
  // The EXR writer stamps the current time unless DateTime is set; an empty value leaves it
  // out, so the same inputs give byte-identical files.
  spec.attribute("DateTime", "");
  return spec;
}

// The writers' files, through a descriptor whose every write is checked here.  Some writers
// do not check their writes (on a full disk the PNG writer reported success for a truncated
// file) and libjpeg's default error handler ends the process with exit(), leaving the
// temporary file behind.  So the writer is always told that a write succeeded; the first
// failure is kept and reported once the writer has closed.
class CheckedFile final : public OIIO::Filesystem::IOProxy {
public:
  explicit CheckedFile(const std::string& path) : IOProxy(path, Write) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) {
      errno_ = errno;
      m_mode = Closed;
    }
  }
  ~CheckedFile() override { close(); }
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;

  const char* proxytype() const override { return "vitrail-checked-file"; }
  bool opened() const override { return fd_ >= 0; }
  void close() override {
    if (fd_ >= 0 && ::close(fd_) != 0 && errno_ == 0) errno_ = errno;
    fd_ = -1;
    m_mode = Closed;
  }
  bool seek(int64_t offset) override {
    if (offset < 0) return false;
    m_pos = offset;
    return true;
  }
  size_t read(void* buf, size_t size) override {
    const size_t n = pread(buf, size, m_pos);
    m_pos += static_cast<int64_t>(n);
    return n;
  }
  size_t write(const void* buf, size_t size) override {
    const size_t n = pwrite(buf, size, m_pos);
    m_pos += static_cast<int64_t>(n);
    return n;
  }
  size_t pread(void* buf, size_t size, int64_t offset) override {
    size_t done = 0;
    while (fd_ >= 0 && done < size) {
      const ssize_t r = ::pread(fd_, static_cast<char*>(buf) + done, size - done,
                                static_cast<off_t>(offset + static_cast<int64_t>(done)));
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) break;
      done += static_cast<size_t>(r);
    }
    return done;
  }
  size_t pwrite(const void* buf, size_t size, int64_t offset) override {
    for (size_t done = 0; fd_ >= 0 && errno_ == 0 && done < size;) {
      const ssize_t w = ::pwrite(fd_, static_cast<const char*>(buf) + done, size - done,
                                 static_cast<off_t>(offset + static_cast<int64_t>(done)));
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) errno_ = w < 0 ? errno : ENOSPC;
      else done += static_cast<size_t>(w);
    }
    size_ = std::max(size_, static_cast<size_t>(offset) + size);
    return size; // the error, if any, is reported after close
  }
  size_t size() const override { return size_; }

  // errno of the first failed open, write or close; 0 when all went through.
  int error_number() const { return errno_; }

private:
  int fd_ = -1;
  int errno_ = 0;
  size_t size_ = 0;
};

// A writer's message names the temporary file; the user knows only the destination.
std::string naming(std::string message, const std::string& temp, const std::string& shown) {
  if (temp.empty() || temp == shown) return message;
  for (auto pos = message.find(temp); pos != std::string::npos; pos = message.find(temp, pos + shown.size()))
    message.replace(pos, temp.size(), shown);
  return message;
}

// OIIO 2.4's TIFF writer through an IOProxy writes a broken file (the header points at the
// Exif directory, without ImageLength): TIFF is written by path.  libtiff checks its own
// writes (a full disk is reported), so it needs no CheckedFile.
bool writes_through_proxy(const OutputFormat& f) { return f.name != "tif"; }

// `proxy`: standard output's buffer; without it the file at `file_path` is written through a
// CheckedFile (or, for TIFF, by path).
Status write_encoded(const EncodedImage& img, const std::string& shown_path,
                     const std::string& file_path, const WriteOptions& o,
                     OIIO::Filesystem::IOProxy* proxy) {
  QuietStderr quiet; // libpng and libtiff print their own diagnostics; the error comes back below
  auto out = OIIO::ImageOutput::create(o.format.oiio_name);
  if (!out) return Error::output(shown_path, "no writer for " + o.format.name + ": " + OIIO::geterror());
  if (!out->supports("ioproxy")) {
    if (proxy) return Error::usage("--format", o.format.name + " cannot be written to standard output");
    return Error::output(shown_path, "the " + o.format.name + " writer cannot write through a checked file");
  }
  std::unique_ptr<CheckedFile> file;
  std::string temp;
  if (!proxy && !writes_through_proxy(o.format)) {
    temp = file_path;
  } else if (!proxy) {
    file = std::make_unique<CheckedFile>(file_path);
    if (!file->opened())
      return Error::output(shown_path, "cannot create a temporary file beside it: " +
                                           std::string(std::strerror(file->error_number())));
    proxy = file.get();
    temp = file_path;
  }
  if (proxy) out->set_ioproxy(proxy);
  const OIIO::ImageSpec spec = make_spec(img, o);
  if (!out->open(file_path, spec))
    return Error::output(shown_path, "cannot write: " + naming(out->geterror(), temp, shown_path));
  const bool ok = out->write_image(type_of(img.sample), img.bytes.data());
  const bool closed = out->close();
  const std::string why = ok && closed ? std::string() : out->geterror();
  out.reset();
  if (file) {
    file->close();
    if (file->error_number() != 0)
      return Error::output(shown_path, std::string("cannot write: ") + std::strerror(file->error_number()));
  }
  if (!ok || !closed) return Error::output(shown_path, "cannot write: " + naming(why, temp, shown_path));
  return {};
}

} // namespace

Status write_output(const LinearRGB& image, const std::string& path, const WriteOptions& options) {
  EncodeOptions enc = options.encode;
  enc.sample = options.format.sample;
  const EncodedImage img = encode_image(image, enc);

  const std::string shown = path == "-" ? "standard output" : path;
  if (path == "-" && writes_through_proxy(options.format)) {
    // Encoded in memory and written out, without a temporary file.
    std::vector<unsigned char> buffer;
    OIIO::Filesystem::IOVecOutput proxy(buffer);
    VT_TRY(write_encoded(img, shown, "stdout." + options.format.name, options, &proxy));
    if (const int e = write_all(STDOUT_FILENO, buffer.data(), buffer.size()))
      return Error::output(shown, std::string("write failed: ") + std::strerror(e));
    return {};
  }

  // A file, a link, a device, a pipe or (for the writers that need a path) standard output:
  // AtomicFile knows how each is written.
  VT_TRY(check_destination(path));
  auto file = std::make_unique<AtomicFile>(path);
  VT_TRY(file->status());
  VT_TRY(write_encoded(img, shown, file->temp_path(), options, nullptr));
  if (options.defer_commit) {
    options.defer_commit->push_back(std::move(file));
    return {};
  }
  return file->commit();
}

} // namespace vitrail
