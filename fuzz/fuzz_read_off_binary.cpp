// libFuzzer target: the binary OFF body. Byte 0 picks the header keyword
// (OFF, COFF, NOFF, STCNOFF: what each vertex carries besides x y z); the
// rest is the body after "<keyword> BINARY\n", so that every input reaches
// the binary counts, vertices and faces.
#include <algorithm>
#include <memory>
#include <string>

#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const keywords[] = {"OFF", "COFF", "NOFF", "STCNOFF"};
  const std::string header = std::string(keywords[data[0] & 3]) + " BINARY\n";
  const std::size_t n = header.size() + size - 1;
  const std::unique_ptr<char[]> file(new char[n]);
  header.copy(file.get(), header.size());
  std::copy(data + 1, data + size, file.get() + header.size());
  ninety::fuzz::read_valid_mesh(file.get(), n, "fuzz.off");
  return 0;
}
