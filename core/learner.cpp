#include "learner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace gaitlab {

namespace {

std::optional<std::string> validateGait(const GaitSpec &gait)
{
    if (auto error = validateDphi(gait.dphi))
        return error;
    return validateTheta(gait.theta);
}

} // namespace

Learner::Learner(Method method, const Settings &settings, const LegLayout &legs,
                 const GaitSpec &gait, std::uint64_t seed)
    : m_seed(seed)
{
    if (const auto error = validate(settings))
        throw std::invalid_argument(*error);
    if (const auto error = validateGait(gait))
        throw std::invalid_argument(*error);
    m_batch = LearnerBatch::create(method, 1, settings, legs, gait);
    reset(seed);
}

std::optional<std::string> Learner::setSettings(const Settings &settings)
{
    if (auto error = validate(settings))
        return error;
    m_batch->setSettings(settings);
    m_stateDirty = true;
    return std::nullopt;
}

std::optional<std::string> Learner::setDphi(double dphi)
{
    if (auto error = validateDphi(dphi))
        return error;
    m_batch->setDphi(dphi);
    return std::nullopt;
}

std::optional<std::string> Learner::setGait(const GaitSpec &gait)
{
    if (auto error = validateGait(gait))
        return error;
    m_batch->setGait(gait);
    return std::nullopt;
}

std::optional<std::string> Learner::setFailedLegs(const LegMask &failed)
{
    if ((failed & ~legs().all()).any())
        return std::string("a failed leg must be a leg of the ") + legs().bodyName() + " (1-" +
               std::to_string(legs().count()) + ")";
    if (failed == legs().all())
        return std::string("at least one leg must keep working");
    m_batch->setFailedLegs(failed);
    m_stateDirty = true;
    return std::nullopt;
}

void Learner::reset(std::uint64_t seed)
{
    m_seed = seed;
    m_batch->reset({seed});
    m_period.reset();
    const Vec4 y = m_batch->cpgState(0);
    m_period.feed(y[0] - y[1], 0.0);
    m_stateDirty = true;
}

std::string firstNonFiniteField(const LearnerState &state)
{
    const auto index = [](const char *name, int i) {
        return std::string(name) + "[" + std::to_string(i) + "]";
    };
    const std::pair<const char *, double> scalars[] = {
        {"time", state.time},   {"eta", state.eta},       {"epsSig", state.epsSig}, {"s", state.s},
        {"sPrev", state.sPrev}, {"sPrev2", state.sPrev2}, {"sHat", state.sHat},     {"p", state.p},
        {"a", state.a},         {"phiHat", state.phiHat}};
    for (const auto &[name, value] : scalars)
        if (!std::isfinite(value))
            return name;
    for (int k = 0; k < kCpgDim; ++k) {
        if (!std::isfinite(state.y[k]))
            return index("y", k);
        if (!std::isfinite(state.wSig[k]))
            return index("wSig", k);
    }
    for (int leg = 0; leg < state.legCount; ++leg) {
        for (int k = 0; k < kCpgDim; ++k)
            if (!std::isfinite(state.w[leg][k]))
                return index("w", leg) + "[" + std::to_string(k) + "]";
        if (!std::isfinite(state.eps[leg]))
            return index("eps", leg);
        if (!std::isfinite(state.m[leg]))
            return index("m", leg);
        if (!std::isfinite(state.pulses[leg]))
            return index("pulses", leg);
    }
    return std::string();
}

std::int64_t Learner::step(std::int64_t n)
{
    // Never past the last iteration a session file can hold.
    n = std::min(n, kMaxIteration - iteration());
    std::int64_t done = 0;
    for (; done < n && !divergence(); ++done) {
        m_batch->step();
        if (divergence())
            break; // the step was undone: the state is the one before it
        const Vec4 y = m_batch->cpgState(0);
        m_period.feed(y[0] - y[1], m_batch->time());
    }
    m_stateDirty = true;
    return done;
}

const LearnerState &Learner::state() const
{
    if (m_stateDirty) {
        m_state = m_batch->instanceState(0);
        m_stateDirty = false;
    }
    return m_state;
}

double Learner::learnedPeriod() const
{
    const LearnerState &s = state();
    if (s.method == Method::Plm && s.started && s.a < 0.0)
        return -1.0 / s.a;
    return cpgPeriod();
}

GaitMeasurement Learner::measureGait() const
{
    return gaitlab::measureGait(m_batch->cpgState(0), m_batch->legWeights(0), settings(), legs(),
                                gait(), failedLegs());
}

void Learner::perturbCpg(const Vec4 &kick)
{
    m_batch->perturbCpg(0, kick);
    m_stateDirty = true;
}

std::optional<std::string> Learner::restore(const LearnerState &state)
{
    if (state.method != method())
        return std::string("the state is of method ") + methodName(state.method) +
               ", the learner of " + methodName(method());
    const auto finite = [](const auto &values) {
        for (double v : values)
            if (!std::isfinite(v))
                return false;
        return true;
    };
    if (state.legCount != legs().count())
        return "the state is of a body with " + std::to_string(state.legCount) +
               " legs, the learner's has " + std::to_string(legs().count());
    if ((state.failed & ~legs().all()).any() || state.failed == legs().all())
        return std::string("the state's failed legs do not fit the body");
    bool ok = finite(state.y) && finite(state.eps) && finite(state.m) && finite(state.wSig) &&
              std::isfinite(state.epsSig) && std::isfinite(state.s) && std::isfinite(state.sPrev) &&
              std::isfinite(state.sPrev2) && std::isfinite(state.p) && std::isfinite(state.a) &&
              state.iteration >= 0;
    for (const Vec4 &w : state.w)
        ok = ok && finite(w);
    if (!ok)
        return std::string("the state holds a non-finite or negative value");
    if (state.iteration > kMaxIteration)
        return "the state's iteration " + std::to_string(state.iteration) +
               " is above the largest, 2^53 = " + std::to_string(kMaxIteration);
    // What follows from the state must be finite too, or it could not be saved again; tried
    // on a scratch batch so that a refusal leaves this learner as it was.
    const auto scratch = LearnerBatch::create(method(), 1, settings(), legs(), gait());
    scratch->setFailedLegs(state.failed);
    scratch->setInstanceState(0, state);
    const std::string field = firstNonFiniteField(scratch->instanceState(0));
    if (!field.empty())
        return "the state is so extreme that " + field + " is not finite";
    m_batch->setFailedLegs(state.failed);
    m_batch->setInstanceState(0, state);
    m_period.reset();
    m_stateDirty = true;
    return std::nullopt;
}

} // namespace gaitlab
