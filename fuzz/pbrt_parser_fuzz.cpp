// libFuzzer target of the pbrt-v4 scene parser (scene/pbrt/parser.h): any bytes either parse
// into the recording target of the tests, which reads every value, or throw lumis::Error. Any
// other exception, a crash, a leak or a sanitizer report is a finding. Seeds: fuzz/corpus/
// pbrt_parser/ (each also runs as a regular test, tests/scene/pbrt_corpus_test.cpp).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lumis/math/error.h"
#include "lumis/scene/pbrt/parser.h"
#include "scene/pbrt_recorder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    // Include and Import read the files an input names (/dev/stdin would block the run); they
    // are tested with real files in tests/scene/pbrt_parser_test.cpp.
    if (text.find("Include") != text.npos || text.find("Import") != text.npos) return -1;
    lumis::pbrt::testing::Recorder recorder;
    try {
        lumis::pbrt::parse_string(text, recorder, "fuzz.pbrt", "/nonexistent");
    } catch (const lumis::Error&) {
    }
    return 0;
}
