// Transform and Mat4: inverses, normals by the inverse transpose, look-at cameras, and the
// errors a degenerate matrix or camera must raise.
#include "lumis/math/transform.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/math/error.h"

namespace lumis {
namespace {

// The tests draw their random numbers from the standard library, not from lumis's PCG32, so a
// bug in a later layer cannot hide one here.
class Random {
  public:
    explicit Random(unsigned seed) : engine_(seed) {}
    float uniform(float lo, float hi) {
        return std::uniform_real_distribution<float>(lo, hi)(engine_);
    }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
    Vec3 vec(float lo, float hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
    Vec3 unit() {
        for (;;) {
            const Vec3 v = vec(-1, 1);
            const float l = length(v);
            if (l > 0.1f && l <= 1.0f) return v / l;
        }
    }

  private:
    std::mt19937 engine_;
};

float scale_factor(Random& r) {
    const float magnitude = r.uniform(0.5f, 2.0f);
    return r.integer(0, 1) ? magnitude : -magnitude;
}

Transform random_look_at(Random& r) {
    for (;;) {
        const Vec3 eye = r.vec(-5, 5), target = r.vec(-5, 5), up = r.unit();
        const Vec3 d = target - eye;
        if (length(d) < 0.5f) continue;
        if (length(cross(normalize(d), up)) < 0.2f) continue; // keep away from degenerate up
        return Transform::look_at(eye, target, up);
    }
}

// 1 to 4 factors, each a translation, a (possibly mirroring, non-uniform) scale or a look-at.
Transform random_transform(Random& r) {
    Transform t;
    const int factors = r.integer(1, 4);
    for (int i = 0; i < factors; ++i) {
        switch (r.integer(0, 2)) {
        case 0:
            t = Transform::translate(r.vec(-10, 10)) * t;
            break;
        case 1:
            t = Transform::scale({scale_factor(r), scale_factor(r), scale_factor(r)}) * t;
            break;
        default:
            t = random_look_at(r) * t;
            break;
        }
    }
    return t;
}

void expect_vec_near(Vec3 a, Vec3 b, float tol, const char* what = "") {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

void expect_matrix_near(const Mat4& a, const Mat4& b, float tol) {
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(a.m[i][j], b.m[i][j], tol) << i << "," << j;
}

TEST(Mat4, IdentityAndProduct) {
    Mat4 a;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) a.m[i][j] = float(1 + i * 4 + j);
    expect_matrix_near(a * Mat4::identity(), a, 0);
    expect_matrix_near(Mat4::identity() * a, a, 0);
    // Row i of a times column j of a, for one entry worked by hand:
    // row 0 = (1,2,3,4), column 1 = (2,6,10,14) -> 2 + 12 + 30 + 56 = 100.
    EXPECT_EQ((a * a).m[0][1], 100.0f);
    EXPECT_EQ(a.transposed().m[0][3], a.m[3][0]);
    EXPECT_EQ(a.transposed().m[2][1], a.m[1][2]);
}

TEST(Mat4, InverseOfRandomMatricesGivesIdentity) {
    Random r(1);
    int tested = 0;
    for (int k = 0; k < 200; ++k) {
        Mat4 a;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) a.m[i][j] = r.uniform(-2, 2);
        for (int i = 0; i < 4; ++i) a.m[i][i] += 4.0f; // diagonally dominant: well conditioned
        const Mat4 inv = a.inverse();
        expect_matrix_near(a * inv, Mat4::identity(), 1e-5f);
        expect_matrix_near(inv * a, Mat4::identity(), 1e-5f);
        ++tested;
    }
    EXPECT_EQ(tested, 200);
}

TEST(Mat4, InverseNeedsPivoting) {
    // A zero on the diagonal: Gauss-Jordan without row swaps would divide by zero.
    Mat4 p;
    p.m[0][1] = 1;
    p.m[1][0] = 1;
    p.m[2][3] = 2;
    p.m[3][2] = 4;
    const Mat4 inv = p.inverse();
    expect_matrix_near(p * inv, Mat4::identity(), 1e-6f);
    EXPECT_FLOAT_EQ(inv.m[3][2], 0.5f);
    EXPECT_FLOAT_EQ(inv.m[2][3], 0.25f);
}

TEST(Mat4, SingularInverseThrows) {
    EXPECT_THROW(Mat4{}.inverse(), Error); // all zeros
    Mat4 rank3 = Mat4::identity();
    rank3.m[2] = rank3.m[1]; // two equal rows
    EXPECT_THROW(rank3.inverse(), Error);
    Mat4 flat = Mat4::identity();
    flat.m[1][1] = 0; // a projection onto the xz plane
    EXPECT_THROW(flat.inverse(), Error);
    EXPECT_THROW(Transform{flat}, Error); // the constructor inverts and must not swallow it
}

TEST(Transform, TranslateAndScaleByHand) {
    const Transform t = Transform::translate({1, -2, 3});
    EXPECT_EQ(t.point({1, 1, 1}), Vec3(2, -1, 4));
    EXPECT_EQ(t.vector({1, 1, 1}), Vec3(1, 1, 1)); // vectors ignore translation
    EXPECT_EQ(t.normal({0, 0, 1}), Vec3(0, 0, 1));
    const Transform s = Transform::scale({2, 3, -4});
    EXPECT_EQ(s.point({1, 1, 1}), Vec3(2, 3, -4));
    expect_vec_near(s.inverse().point({2, 3, -4}), {1, 1, 1}, 1e-6f);
    // Composition applies the right factor first: scale, then translate.
    const Transform ts = t * s;
    EXPECT_EQ(ts.point({1, 1, 1}), Vec3(3, 1, -1));
    const Transform st = s * t;
    EXPECT_EQ(st.point({1, 1, 1}), Vec3(4, -3, -16));
}

TEST(Transform, InverseRoundTripsPoints) {
    Random r(2);
    for (int k = 0; k < 500; ++k) {
        const Transform t = random_transform(r);
        const Transform inv = t.inverse();
        // The kept inverse agrees with a fresh numerical inverse of the matrix.
        const Transform numeric(t.matrix());
        for (int j = 0; j < 4; ++j) {
            const Vec3 p = r.vec(-10, 10);
            const Vec3 q = t.point(p);
            const float tol = 1e-4f * (1.0f + length(p) + length(q));
            expect_vec_near(inv.point(q), p, tol, "inverse().point(point(p))");
            expect_vec_near(t.point(inv.point(p)), p, tol, "point(inverse().point(p))");
            expect_vec_near(numeric.inverse().point(q), p, tol, "numeric inverse");
            const Vec3 v = r.vec(-1, 1);
            expect_vec_near(inv.vector(t.vector(v)), v, 1e-4f * (1 + length(t.vector(v))),
                            "vectors");
        }
        expect_matrix_near(t.matrix() * inv.matrix(), Mat4::identity(), 1e-3f);
    }
}

TEST(Transform, NormalsStayPerpendicularToTransformedTangents) {
    Random r(3);
    for (int k = 0; k < 500; ++k) {
        const Transform t = random_transform(r);
        const Vec3 n = r.unit();
        const Vec3 tangent = normalize(cross(n, r.unit()));
        const Vec3 tv = t.vector(tangent), tn = t.normal(n);
        ASSERT_GT(length(tn), 0);
        EXPECT_NEAR(dot(tv, tn) / (length(tv) * length(tn)), 0.0f, 1e-4f);
    }
    // Non-uniform scale worked by hand: the plane x + y = 0 stretched by 2 in x has normal
    // (1, 2, 0)/√5, not the transformed vector (2, 1, 0).
    const Vec3 n = normalize(Transform::scale({2, 1, 1}).normal({1, 1, 0}));
    expect_vec_near(n, normalize(Vec3(1, 2, 0)), 1e-6f);
    // Translation does not move normals.
    expect_vec_near(Transform::translate({5, 6, 7}).normal({0, 1, 0}), {0, 1, 0}, 0);
}

TEST(Transform, LookAtMapsCameraAxesToTheView) {
    Random r(4);
    for (int k = 0; k < 200; ++k) {
        const Vec3 eye = r.vec(-5, 5), target = r.vec(-5, 5), up = r.unit() * r.uniform(0.5f, 3);
        if (length(target - eye) < 0.5f ||
            length(cross(normalize(target - eye), normalize(up))) < 0.2f)
            continue;
        const Transform cam = Transform::look_at(eye, target, up);
        const Vec3 dir = normalize(target - eye);
        expect_vec_near(cam.point({0, 0, 0}), eye, 1e-5f, "origin -> eye");
        expect_vec_near(cam.vector({0, 0, 1}), dir, 1e-5f, "+z -> view direction");
        expect_vec_near(cam.point({0, 0, length(target - eye)}), target, 1e-4f, "target");
        const Vec3 x = cam.vector({1, 0, 0}), y = cam.vector({0, 1, 0});
        // A rigid, orthonormal frame whose +y leans toward `up` and whose +x is level.
        EXPECT_NEAR(length(x), 1, 1e-5f);
        EXPECT_NEAR(length(y), 1, 1e-5f);
        EXPECT_NEAR(dot(x, y), 0, 1e-5f);
        EXPECT_NEAR(dot(x, dir), 0, 1e-5f);
        EXPECT_NEAR(dot(x, up), 0, 1e-5f);
        EXPECT_GT(dot(y, up), 0);
        // (right, up, forward) with right = up × forward, pbrt's convention.
        expect_vec_near(cross(y, dir), x, 1e-5f, "x = y × z");
        // The inverse takes world points into camera space.
        expect_vec_near(cam.inverse().point(target), {0, 0, length(target - eye)}, 1e-4f);
    }
    // Looking down +z with +y up from the origin is the identity.
    const Transform id = Transform::look_at({0, 0, 0}, {0, 0, 1}, {0, 1, 0});
    expect_matrix_near(id.matrix(), Mat4::identity(), 1e-7f);
}

TEST(Transform, LookAtWithUpParallelToTheViewThrows) {
    EXPECT_THROW(Transform::look_at({0, 0, 0}, {0, 0, 1}, {0, 0, 1}), Error);
    EXPECT_THROW(Transform::look_at({0, 0, 0}, {0, 0, 1}, {0, 0, -3}), Error);
    EXPECT_THROW(Transform::look_at({1, 2, 3}, {2, 3, 4}, {5, 5, 5}), Error);
    EXPECT_NO_THROW(Transform::look_at({1, 2, 3}, {2, 3, 4}, {0, 1, 0}));
}

// BUG (see the report): a degenerate look-at whose basis is NaN rather than merely parallel
// slips past the guard `length(c) < 1e-6f` (every comparison with NaN is false), and returns a
// NaN camera instead of throwing: eye == target (normalize of a zero vector) or a zero up.
TEST(Transform, DegenerateLookAtThrowsInsteadOfReturningNaN) {
    EXPECT_THROW(Transform::look_at({1, 2, 3}, {1, 2, 3}, {0, 1, 0}), Error);
    EXPECT_THROW(Transform::look_at({1, 2, 3}, {1, 2, 4}, {0, 0, 0}), Error);
}

} // namespace
} // namespace lumis
