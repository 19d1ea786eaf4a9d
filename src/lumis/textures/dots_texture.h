// pbrt-v4's "dots" texture (PBRT 3rd ed., sec. 10.6.2): random polka dots in (s, t) from a 2D
// mapping. The plane is cut into unit cells centred on the integer points; a cell holds a dot
// where the noise at its corner is positive (about half of them), of radius 0.35, its centre
// shifted by up to 0.15 in s and t by two more noise values, so that it stays inside the cell.
// "inside" (default 1) inside a dot, "outside" (default 0) elsewhere; not filtered, as in
// pbrt-v4.
#pragma once

#include <memory>

#include "lumis/textures/texture_mapping.h"

namespace lumis {

bool inside_polka_dot(Vec2 st);

template <typename T>
class DotsTexture final : public Texture<T> {
  public:
    DotsTexture(const TextureMapping2D& mapping, std::shared_ptr<const Texture<T>> inside,
                std::shared_ptr<const Texture<T>> outside)
        : mapping_(mapping), inside_(std::move(inside)), outside_(std::move(outside)) {}
    T evaluate(const TextureEvalContext& ctx) const override {
        return (inside_polka_dot(mapping_.map(ctx).st) ? inside_ : outside_)->evaluate(ctx);
    }

  private:
    TextureMapping2D mapping_;
    std::shared_ptr<const Texture<T>> inside_, outside_;
};

} // namespace lumis
