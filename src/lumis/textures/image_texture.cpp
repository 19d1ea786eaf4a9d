#include "lumis/textures/image_texture.h"

namespace lumis {

TextureLookup image_lookup(const TexCoord2D& c) {
    return {c.st.x, 1 - c.st.y, c.dsdx, -c.dtdx, c.dsdy, -c.dtdy};
}

} // namespace lumis
