// The one function every fuzz target defines (libFuzzer's entry point). Built two ways
// (CMakeLists.txt): with clang's -fsanitize=fuzzer when PENUMBRA_FUZZ is on (tools/fuzz.sh), and
// always with replay_main.cpp, a driver that feeds it each file of a corpus, so the corpus runs
// as a ctest with any compiler. A target returns 0; a bug shows as a crash, a sanitizer report
// or a failed CHECK, never as a return value.
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
