#include "output/write_output.hpp"

#include "core/atomic_file.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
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

Status write_encoded(const EncodedImage& img, const std::string& shown_path,
                     const std::string& file_path, const WriteOptions& o,
                     OIIO::Filesystem::IOProxy* proxy) {
  auto out = OIIO::ImageOutput::create(o.format.oiio_name);
  if (!out) return Error::output(shown_path, "no writer for " + o.format.name + ": " + OIIO::geterror());
  if (proxy) {
    if (!out->supports("ioproxy"))
      return Error::usage("--format", o.format.name + " cannot be written to standard output");
    out->set_ioproxy(proxy);
  }
  const OIIO::ImageSpec spec = make_spec(img, o);
  if (!out->open(file_path, spec)) return Error::output(shown_path, "cannot write: " + out->geterror());
  const bool ok = out->write_image(type_of(img.sample), img.bytes.data());
  const bool closed = out->close();
  if (!ok || !closed) return Error::output(shown_path, "cannot write: " + out->geterror());
  return {};
}

} // namespace

Status write_output(const LinearRGB& image, const std::string& path, const WriteOptions& options) {
  EncodeOptions enc = options.encode;
  enc.sample = options.format.sample;
  const EncodedImage img = encode_image(image, enc);

  if (path == "-") {
    std::vector<unsigned char> buffer;
    OIIO::Filesystem::IOVecOutput proxy(buffer);
    VT_TRY(write_encoded(img, "standard output", "stdout." + options.format.name, options, &proxy));
    std::size_t done = 0;
    while (done < buffer.size()) {
      const ssize_t n = ::write(STDOUT_FILENO, buffer.data() + done, buffer.size() - done);
      if (n <= 0) return Error::output("standard output", "write failed");
      done += static_cast<std::size_t>(n);
    }
    return {};
  }

  VT_TRY(check_destination(path));
  AtomicFile file(path);
  VT_TRY(write_encoded(img, path, file.temp_path(), options, nullptr));
  return file.commit();
}

} // namespace vitrail
