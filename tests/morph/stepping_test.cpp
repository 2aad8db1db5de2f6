// DeltaMorph and Stepper: the fast, inexact modes. Their drift from the direct morph is measured
// on real data and checked against the bound derived in morph/README.md ("Stepping drift"):
// after k of n steps every float x is within (k + 6)·ulp(max(|a|, |b|)) of morph(a, b, k/n),
// because each of the k additions rounds once (≤ ½ ulp of a value below 2·max(|a|, |b|), so
// ≤ 1 ulp of max(|a|, |b|)), fl(b − a) and fl(d / n) add at most 3 ulp over the whole walk,
// and the reference itself is off by ≤ 2.5 ulp (its t = fl(k/n) and its final rounding).
#include <gtest/gtest.h>

#include <cfloat>
#include <cstdio>

#include "test_support.hpp"

namespace mmm::morph {
namespace {

using test::bits;
using test::read_test_obj;

/// The spacing of floats at |x| (for 0 and denormals, the smallest denormal).
double ulp_at(float x) {
    const float magnitude = std::fabs(x);
    if (magnitude < FLT_MIN) return FLT_TRUE_MIN;
    return std::ldexp(1.0, std::ilogb(magnitude) - 23);
}

struct Drift {
    double max_abs = 0;               ///< largest |stepped − direct| over all floats and steps
    double max_ulps = 0;              ///< the same in ulp(max(|a|, |b|)) of each float
    double worst_ratio_to_bound = 0;  ///< max over k of drift / (k + 6), in those ulps
    int floats_not_b_at_end = 0;      ///< floats that are not b after n steps
};

Drift measure_drift(const Frame& a, const Frame& b, int steps) {
    const DeltaMorph deltas(a, b);
    Stepper stepper(deltas, steps);
    const std::vector<float> fa = flatten_attributes(a), fb = flatten_attributes(b);
    Drift drift;
    for (int k = 1; k <= steps; ++k) {
        stepper.step();
        const float t = static_cast<float>(k) / static_cast<float>(steps);
        const std::vector<float> direct = flatten_attributes(morph(a, b, t, {.renormalize_normals = false}));
        const std::span<const float> stepped = stepper.state();
        for (std::size_t i = 0; i < direct.size(); ++i) {
            const double error = std::fabs(static_cast<double>(stepped[i]) - static_cast<double>(direct[i]));
            const double ulps = error / ulp_at(std::max(std::fabs(fa[i]), std::fabs(fb[i])));
            drift.max_abs = std::max(drift.max_abs, error);
            drift.max_ulps = std::max(drift.max_ulps, ulps);
            drift.worst_ratio_to_bound = std::max(drift.worst_ratio_to_bound, ulps / (k + 6));
        }
    }
    for (std::size_t i = 0; i < fb.size(); ++i)
        drift.floats_not_b_at_end += bits(stepper.state()[i]) != bits(fb[i]);
    return drift;
}

struct DriftCase {
    const char* base;
    const char* target;
    int steps;
    /// Recorded measurement (deterministic). It is n/2: the same increment is added every step,
    /// so the rounding error of each addition has the same sign and size, and the drift grows
    /// linearly (not like a random walk's √k); ½ ulp per step is the worst case for that.
    double measured_max_ulps;
};

class StepperDrift : public testing::TestWithParam<DriftCase> {};

TEST_P(StepperDrift, StaysWithinTheDerivedBound) {
    const DriftCase& c = GetParam();
    const Frame a = read_test_obj(c.base), b = read_test_obj(c.target);
    const Drift drift = measure_drift(a, b, c.steps);
    std::printf(
        "%s, %d steps: max drift %.3g abs, %.2f ulp (bound %d ulp at k = n; worst drift/bound %.3f), "
        "%d of %zu floats not b at the end\n",
        c.target, c.steps, drift.max_abs, drift.max_ulps, c.steps + 6, drift.worst_ratio_to_bound,
        drift.floats_not_b_at_end, flatten_attributes(b).size());
    EXPECT_LE(drift.worst_ratio_to_bound, 1.0);
    EXPECT_EQ(drift.max_ulps, c.measured_max_ulps);
}

INSTANTIATE_TEST_SUITE_P(
    RealData, StepperDrift,
    testing::Values(DriftCase{"AnimatedMorphSphere/AnimatedMorphSphere_base.obj",
                              "AnimatedMorphSphere/AnimatedMorphSphere_target0.obj", 6, 3},
                    DriftCase{"AnimatedMorphSphere/AnimatedMorphSphere_base.obj",
                              "AnimatedMorphSphere/AnimatedMorphSphere_target0.obj", 60, 30},
                    DriftCase{"AnimatedMorphSphere/AnimatedMorphSphere_base.obj",
                              "AnimatedMorphSphere/AnimatedMorphSphere_target0.obj", 600, 299},
                    DriftCase{"MorphStressTest/MorphStressTest_base.obj",
                              "MorphStressTest/MorphStressTest_target0_Key_1.obj", 6, 3},
                    DriftCase{"MorphStressTest/MorphStressTest_base.obj",
                              "MorphStressTest/MorphStressTest_target0_Key_1.obj", 60, 30},
                    DriftCase{"MorphStressTest/MorphStressTest_base.obj",
                              "MorphStressTest/MorphStressTest_target0_Key_1.obj", 600, 297}),
    [](const testing::TestParamInfo<DriftCase>& param_info) {
        const std::string target = param_info.param.target;
        return target.substr(0, target.find('/')) + "_" + std::to_string(param_info.param.steps) + "_steps";
    });

TEST(DeltaMorph, EvaluateIsBaseAtZeroAndCloseToTheMorphElsewhere) {
    const Frame a = read_test_obj("AnimatedMorphCube/AnimatedMorphCube_base.obj");
    const Frame b = read_test_obj("AnimatedMorphCube/AnimatedMorphCube_target1.obj");
    const DeltaMorph deltas(a, b);
    Frame out;
    deltas.evaluate(0.0f, out);
    EXPECT_EQ(out.positions, a.positions);
    deltas.evaluate(0.4f, out);
    const Frame direct = morph(a, b, 0.4f);
    for (std::size_t i = 0; i < a.positions.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            // base + fl(fl(b − a)·t) rounds three times: ≤ 3 ulp of max(|a|, |b|) from the direct one.
            const float m = std::max(std::fabs(a.positions[i][c]), std::fabs(b.positions[i][c]));
            EXPECT_LE(std::fabs(out.positions[i][c] - direct.positions[i][c]), 3.0 * ulp_at(m)) << i;
        }
    }
}

TEST(Stepper, StartsAtABitForBitAndCountsSteps) {
    const Frame a = read_test_obj("AnimatedMorphCube/AnimatedMorphCube_base.obj");
    const Frame b = read_test_obj("AnimatedMorphCube/AnimatedMorphCube_target0.obj");
    const DeltaMorph deltas(a, b);
    Stepper stepper(deltas, 10);
    EXPECT_EQ(stepper.index(), 0);
    EXPECT_EQ(test::fnv1a(stepper.current()), test::fnv1a(a));
    stepper.step();
    stepper.step();
    EXPECT_EQ(stepper.index(), 2);
    EXPECT_EQ(stepper.current().indices, a.indices);
}

}  // namespace
}  // namespace mmm::morph
