// The OpenImageIO plugin (src/plugins/, built as the module lumis_oiio), loaded with dlopen on
// first use: from the build tree where CMake put it, or else beside the running executable
// (src/plugins/oiio_reader.h says why OpenImageIO is not linked in).
#pragma once

namespace lumis {

// The address of one of the plugin's C functions. Throws lumis::Error if the plugin cannot be
// loaded or lacks the symbol.
void* oiio_plugin_symbol(const char* name);

} // namespace lumis
