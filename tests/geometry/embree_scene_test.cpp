// The batched Embree queries answer exactly what the one-ray queries answer: the renderer traces
// camera rays and shadow rays in batches, the tests and the single-ray estimator one by one, and
// both must see the same scene.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "lumis/geometry/embree_scene.h"
#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/warp.h"

namespace lumis {
namespace {

// Two spheres and a floor quad; rays leave points in a box around them in uniform directions.
class EmbreeBatchTest : public ::testing::Test {
  protected:
    void SetUp() override {
        scene_.add_mesh(TriangleMesh::quad({-4, -4, 0}, {4, -4, 0}, {4, 4, 0}, {-4, 4, 0}));
        scene_.add_sphere(Sphere{{0, 0, 1}, 0.8f});
        scene_.add_sphere(Sphere{{1.5f, 0.5f, 0.6f}, 0.3f});
        scene_.commit();
    }

    // n rays; `coherent` ones share an origin and spread over a narrow cone, like a tile's
    // camera rays; the others are anywhere. Every third ray has a finite t_max.
    std::vector<Ray> rays(int n, bool coherent, uint64_t seed) const {
        Pcg32 rng(seed, 1);
        std::vector<Ray> out;
        for (int i = 0; i < n; ++i) {
            const Vec2 u(rng.next_float(), rng.next_float());
            Ray r;
            if (coherent) {
                r.o = {0.2f, -5, 1};
                r.d = normalize(Vec3(0, 1, 0) + Vec3(0.4f * u.x - 0.2f, 0, 0.8f * u.y - 0.6f));
            } else {
                r.o = {8 * rng.next_float() - 4, 8 * rng.next_float() - 4, 3 * rng.next_float()};
                r.d = sample_uniform_sphere(u);
            }
            if (i % 3 == 0) r.t_max = 4 * rng.next_float();
            out.push_back(r);
        }
        return out;
    }

    EmbreeScene scene_;
};

// Each kind of ray batch, traced with each coherence hint.
const std::vector<std::pair<bool, RayCoherence>> kBatchCases = {{true, RayCoherence::coherent},
                                                                {true, RayCoherence::incoherent},
                                                                {false, RayCoherence::coherent},
                                                                {false, RayCoherence::incoherent}};

TEST_F(EmbreeBatchTest, BatchIntersectAgreesWithOneRayAtATime) {
    for (const auto& [coherent, hint] : kBatchCases) {
        // 600 rays: more than one internal chunk of 256, and a partial last chunk.
        const std::vector<Ray> rs = rays(600, coherent, coherent ? 3 : 4);
        std::vector<std::optional<GeometryHit>> hits(rs.size());
        scene_.intersect_batch(rs, hits, hint);
        int hit_count = 0;
        for (size_t i = 0; i < rs.size(); ++i) {
            const auto one = scene_.intersect(rs[i]);
            ASSERT_EQ(hits[i].has_value(), one.has_value()) << "ray " << i;
            if (!one) continue;
            ++hit_count;
            EXPECT_EQ(hits[i]->geometry_id, one->geometry_id) << i;
            EXPECT_NEAR(hits[i]->t, one->t, 1e-5f * one->t) << i;
            EXPECT_EQ(hits[i]->primitive_id, one->primitive_id) << i;
            EXPECT_NEAR(hits[i]->u, one->u, 1e-5f) << i;
            EXPECT_NEAR(hits[i]->v, one->v, 1e-5f) << i;
        }
        // Both outcomes occur, so the comparison means something.
        EXPECT_GT(hit_count, 100) << coherent;
        EXPECT_LT(hit_count, int(rs.size()) - 20) << coherent;
    }
}

TEST_F(EmbreeBatchTest, BatchOcclusionAgreesWithOneRayAtATime) {
    for (const auto& [coherent, hint] : kBatchCases) {
        const std::vector<Ray> rs = rays(600, coherent, coherent ? 5 : 6);
        std::vector<uint8_t> blocked(rs.size(), 7);
        scene_.occluded_batch(rs, blocked, hint);
        int blocked_count = 0;
        for (size_t i = 0; i < rs.size(); ++i) {
            ASSERT_EQ(bool(blocked[i]), scene_.occluded(rs[i])) << "ray " << i;
            ASSERT_LE(blocked[i], 1) << "every slot is written";
            blocked_count += blocked[i];
        }
        EXPECT_GT(blocked_count, 100) << coherent;
        EXPECT_LT(blocked_count, int(rs.size()) - 20) << coherent;
    }
}

TEST_F(EmbreeBatchTest, EmptyBatchesAndSizeMismatches) {
    scene_.intersect_batch({}, {}, RayCoherence::coherent);
    scene_.occluded_batch({}, {}, RayCoherence::incoherent);
    const std::vector<Ray> rs = rays(4, true, 1);
    std::vector<std::optional<GeometryHit>> hits(3);
    std::vector<uint8_t> blocked(5);
    EXPECT_THROW(scene_.intersect_batch(rs, hits, RayCoherence::coherent), Error);
    EXPECT_THROW(scene_.occluded_batch(rs, blocked, RayCoherence::coherent), Error);
}

} // namespace
} // namespace lumis
