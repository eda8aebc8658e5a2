// libFuzzer target: the binary STL body. The input after its first byte is
// the facet data; the 84-byte header in front of it declares as many facets
// as that data holds, so that the size check takes the file for binary and
// every input reaches the facet parsing and the weld. Byte 0: bit 0 declares
// one facet more (a truncated file), bit 1 starts the header with "solid"
// (as many exporters write it).
#include <algorithm>
#include <memory>
#include <string>

#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::size_t body = size - 1;
  const uint32_t facets = static_cast<uint32_t>(body / 50 + (data[0] & 1));
  std::string header = (data[0] & 2) ? "solid fuzz" : "fuzz";
  header.resize(80, ' ');
  for (int i = 0; i < 4; ++i) header += static_cast<char>((facets >> (8 * i)) & 0xFF);
  // Exactly the file's size on the heap, so that a read past its end is an
  // ASan report.
  const std::size_t n = header.size() + body;
  const std::unique_ptr<char[]> file(new char[n]);
  header.copy(file.get(), header.size());
  std::copy(data + 1, data + size, file.get() + header.size());
  ninety::fuzz::read_valid_mesh(file.get(), n, "fuzz.stl");
  return 0;
}
