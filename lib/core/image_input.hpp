// Opening an image file for reading with the reader its content names.
//
// OpenImageIO picks a reader by the file name's extension, and offers a file it cannot place
// that way to every reader in turn.  Its FFmpeg reader takes any name that ends, case aside,
// in "qt", "avi", "mov", "mp4", "mpg", "3gp" and a few more, extension or not, and then fails
// to decode a still image or throws (std::length_error on a damaged PNG, which would end
// vitrail).  A PNG piped in on standard input and buffered as vitrail-stdin-XXXXXX was read
// as a film whenever the random tail ended in "Qt" or "avi": about one read in 700, the flaky
// Corpus.StandardInput of 2026-12-16 to 12-21.  A photo named frame_Qt met the same fate
// every time.  So vitrail chooses the reader itself: first the one the file's first bytes
// name, then the one its extension names, then every other; never the film reader (vitrail
// reads still images), and a reader that throws counts as one that cannot read the file.
#pragma once

#include <OpenImageIO/imageio.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace vitrail {

struct SniffedFormat {
  const char* oiio_name; // the reader's name in OpenImageIO ("png", "openexr", ...)
  const char* suffix;    // the extension a file of it is given (".png", ".exr", ...)
};

// The format that a file's first `n` bytes (`head`; 16 are enough) announce, or nullptr.
// Known: PNG, JPEG, OpenEXR, TIFF (and BigTIFF), WebP, GIF, Radiance HDR, BMP, PNM.
const SniffedFormat* sniff_image_format(const unsigned char* head, std::size_t n);

// What is wrong with a DPX file's header, given its first `n` bytes (36 are enough) and its
// length: "" when the bytes are not DPX or their sizes fit the file.  open_image_input never
// offers a file with such a header to OpenImageIO's DPX reader, which believes the sizes.
std::string dpx_header_fault(const unsigned char* head, std::size_t n, std::uint64_t file_size);

// The file opened by the first reader that can (see above), or null with the reason in `why`:
// the complaint of the reader that the content or the extension named, else that no reader
// knows the format.
std::unique_ptr<OIIO::ImageInput> open_image_input(const std::string& path, const OIIO::ImageSpec& config,
                                                   std::string& why);

} // namespace vitrail
