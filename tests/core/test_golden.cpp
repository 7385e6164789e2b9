#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <string>

#include "learner.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

// Golden numbers: the state after 20000 iterations for seed 7, written as hex floats. Any
// change to the arithmetic, however small, changes these bits. If a change is meant to
// change the numbers, re-derive them and say why in the commit.

namespace {

std::map<std::string, double> flatten(const LearnerState &s)
{
    std::map<std::string, double> values;
    for (int k = 0; k < kCpgDim; ++k)
        values["y" + std::to_string(k)] = s.y[k];
    for (int i = 0; i < kSixLegs; ++i)
        for (int k = 0; k < kCpgDim; ++k)
            values["w" + std::to_string(i) + "_" + std::to_string(k)] = s.w[i][k];
    if (s.method == Method::Plm) {
        for (int i = 0; i < kSixLegs; ++i)
            values["m" + std::to_string(i)] = s.m[i];
        values["a"] = s.a;
        values["p"] = s.p;
        values["eps_sig"] = s.epsSig;
        for (int k = 0; k < kCpgDim; ++k)
            values["wsig" + std::to_string(k)] = s.wSig[k];
    } else {
        for (int i = 0; i < kSixLegs; ++i)
            values["eps" + std::to_string(i)] = s.eps[i];
    }
    return values;
}

void expectGolden(Method method, double dphi, const std::map<std::string, double> &golden)
{
    Learner learner(method, Settings{}, dphi, 7);
    learner.step(20000);
    const auto values = flatten(learner.state());
    ASSERT_EQ(values.size(), golden.size());
    for (const auto &[name, expected] : golden) {
        ASSERT_EQ(values.count(name), 1u) << name;
        EXPECT_EQ(values.at(name), expected) << name << ": " << std::hexfloat << values.at(name);
    }
}

} // namespace

TEST(Golden, PhaseLearnerTransitionSeed7)
{
    expectGolden(Method::Plm, 2.0 * kPi / 3.0,
                 {
                     {"y0", 0x1.8bc7ff7e04badp-2},      {"y1", -0x1.86308c0c8e2a1p-2},
                     {"y2", 0x1.34786cd8247d5p-2},      {"y3", 0x1.900b89de4263fp-4},
                     {"w0_0", 0x1.62ee3c4738617p-3},    {"w0_1", 0x1.2eaf9e011a07bp-3},
                     {"w0_2", 0x1.2046b2845683ap-2},    {"w0_3", 0x1.bc74c11f2f951p-5},
                     {"w1_0", 0x1.412d649fe20bp-3},     {"w1_1", 0x1.528d0914b7a1fp-3},
                     {"w1_2", 0x1.c94e9d7ab14a6p-5},    {"w1_3", 0x1.1e6f02a556826p-2},
                     {"w2_0", -0x1.c65c7f5be77c5p-3},   {"w2_1", 0x1.3c1ca081fc182p-2},
                     {"w2_2", 0x1.1fa966e48104fp-4},    {"w2_3", 0x1.3fe4583064469p-2},
                     {"w3_0", 0x1.38c287990f1ap-2},     {"w3_1", -0x1.b1fae2c1e893dp-3},
                     {"w3_2", 0x1.3fb7a87f90108p-2},    {"w3_3", 0x1.19f84c8b8170dp-4},
                     {"w4_0", 0x1.e711523c1178dp-2},    {"w4_1", -0x1.784c21fbe55c2p-2},
                     {"w4_2", 0x1.da205d6bde96ep-3},    {"w4_3", 0x1.2c9b957cc19edp-3},
                     {"w5_0", -0x1.716384a51afd2p-2},   {"w5_1", 0x1.e8be0de24dbcap-2},
                     {"w5_2", 0x1.31b496d4c4165p-3},    {"w5_3", 0x1.d19987bed0699p-3},
                     {"m0", 0x1.7108ccc067b79p-2},      {"m1", 0x1.c040cedc4fc88p+1},
                     {"m2", 0x1.3b01e5395ba87p+1},      {"m3", 0x1.6690cd3ecf3dp+2},
                     {"m4", 0x1.235922db2a784p+2},      {"m5", 0x1.692520e4243eap+0},
                     {"a", -0x1.cba2ddd0b071ap-2},      {"p", 0x1.76ec9b2717611p-3},
                     {"eps_sig", 0x1.8d13be91e82c6p-7}, {"wsig0", 0x1.0b299ea632ef3p-2},
                     {"wsig1", 0x1.e2c49a5a0bf62p-9},   {"wsig2", 0x1.31340b51a3f42p-2},
                     {"wsig3", 0x1.91addab7a45a8p-5},
                 });
}

TEST(Golden, SpecialNormLearnerTripodSeed7)
{
    expectGolden(Method::Snm, kPi,
                 {
                     {"y0", 0x1.8bc7ff7e04badp-2},    {"y1", -0x1.86308c0c8e2a1p-2},
                     {"y2", 0x1.34786cd8247d5p-2},    {"y3", 0x1.900b89de4263fp-4},
                     {"w0_0", 0x1.deb61fbddf39ap-2},  {"w0_1", -0x1.b46b27435b908p-2},
                     {"w0_2", 0x1.126628eaa6a62p-2},  {"w0_3", 0x1.fb0eb4501e0c5p-4},
                     {"w1_0", -0x1.b2ac349763f84p-2}, {"w1_1", 0x1.e2f817a293c0fp-2},
                     {"w1_2", 0x1.00d30658c0629p-3},  {"w1_3", 0x1.0f85eb5831e38p-2},
                     {"w2_0", 0x1.deb7a9ec7a4a6p-2},  {"w2_1", -0x1.b469b7034ca37p-2},
                     {"w2_2", 0x1.1265f7c2fc519p-2},  {"w2_3", 0x1.fb037137d4591p-4},
                     {"w3_0", -0x1.b26cd1006fef4p-2}, {"w3_1", 0x1.e35142966ab11p-2},
                     {"w3_2", 0x1.013f1cfc217d1p-3},  {"w3_3", 0x1.0f315687638bdp-2},
                     {"w4_0", -0x1.b2975e527f83p-2},  {"w4_1", 0x1.e315405bb22c7p-2},
                     {"w4_2", 0x1.00f588a13ea54p-3},  {"w4_3", 0x1.0f6a9d1403b73p-2},
                     {"w5_0", 0x1.de1da1ced663ap-2},  {"w5_1", -0x1.b4c722ea48ba3p-2},
                     {"w5_2", 0x1.12f8de04ff019p-2},  {"w5_3", 0x1.f98481109fe21p-4},
                     {"eps0", 0x1.60573d6b7752bp-5},  {"eps1", 0x1.6a1ebe6c52e49p-5},
                     {"eps2", 0x1.60620ed638f02p-5},  {"eps3", 0x1.69a2aefade10ep-5},
                     {"eps4", 0x1.69f503bbab676p-5},  {"eps5", 0x1.623b211f997d7p-5},
                 });
}

TEST(Determinism, SameSeedSameBitsDifferentSeedDifferentNumbers)
{
    for (Method method : {Method::Plm, Method::Snm}) {
        Learner first(method, Settings{}, kPi / 3.0, 11);
        Learner second(method, Settings{}, kPi / 3.0, 11);
        Learner other(method, Settings{}, kPi / 3.0, 12);
        first.step(5000);
        second.step(5000);
        other.step(5000);
        EXPECT_EQ(flatten(first.state()), flatten(second.state()));
        EXPECT_NE(flatten(first.state()), flatten(other.state()));
        // A reset with the same seed replays the same run.
        first.reset(11);
        first.step(5000);
        EXPECT_EQ(flatten(first.state()), flatten(second.state()));
    }
}

TEST(Determinism, CpgNoiseIsSeeded)
{
    Settings noisy;
    noisy.cpgNoise = 0.05;
    Learner a(Method::Plm, noisy, kPi, 3);
    Learner b(Method::Plm, noisy, kPi, 3);
    Learner c(Method::Plm, noisy, kPi, 4);
    EXPECT_EQ(a.state().y, b.state().y);
    EXPECT_NE(a.state().y, c.state().y);
    EXPECT_NE(a.state().y[0], 0.1);
}
