// The PNG reader (stb_image behind decode_png): `compare` and the golden-image tests read
// PNGs a user names.
#include "core/image.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string error;
  sb::decode_png(sb::fuzz::as_text(data, size), &error);
  return 0;
}
