#include "hexapodworld.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "supportpolygon.h"

namespace gaitlab {

namespace {

constexpr double kScale = 10.0;       // Box2D units per metre (1 unit = 1 dm)
constexpr double kMaxSubstep = 0.005; // s
constexpr int kMaxSubsteps = 200;
constexpr int kVelocityIterations = 12;
constexpr int kPositionIterations = 6;
constexpr double kMaxStanceSpeed = 1.0; // m/s, a cap for absurd periods
constexpr double kMaxSwingSpeed = 3.0;  // m/s
constexpr double kHandoverIterations = 2.0;
// A stance leg's spring-damper: stiff enough that the anchor trails its foot by about a
// millimetre under the trunk's drag (a few tenths of a newton), damped near critically.
constexpr double kLegStiffness = 400.0; // N/m
constexpr double kLegDamping = 25.0;    // N s/m
constexpr double kMaxStretch = 0.5;     // step lengths a foot may lag its anchor before it slips

b2Vec2 toB2(Point2 p)
{
    return b2Vec2(static_cast<float>(p.x * kScale), static_cast<float>(p.y * kScale));
}

Point2 fromB2(const b2Vec2 &v)
{
    return {static_cast<double>(v.x) / kScale, static_cast<double>(v.y) / kScale};
}

double distance(Point2 a, Point2 b)
{
    return std::hypot(a.x - b.x, a.y - b.y);
}

// The pairs hipSpacing apart, centred on the trunk; left hips on +y.
Point2 hipOf(const HexapodConfig &config, int leg)
{
    const LegLayout &legs = config.legs;
    const double centre = 0.5 * (legs.pairs() - 1);
    const double x = (legs.rank(leg) - centre) * config.hipSpacing;
    const double y = (legs.isLeft(leg) ? 0.5 : -0.5) * config.trunkWidth;
    return {x, y};
}

bool inRange(double value, double lo, double hi)
{
    return std::isfinite(value) && value >= lo && value <= hi;
}

} // namespace

HexapodWorld::HexapodWorld(const HexapodConfig &config) : m_config(config)
{
    if (validate(config))
        m_config = HexapodConfig{};
    build();
}

HexapodWorld::~HexapodWorld() = default;

std::optional<std::string> HexapodWorld::validate(const HexapodConfig &c)
{
    struct Check
    {
        const char *name;
        double value, lo, hi;
    };
    const Check checks[] = {
        {"step length", c.stepLength, 0.005, 0.1},
        {"trunk length", c.trunkLength, 0.05, 1.0},
        {"trunk width", c.trunkWidth, 0.02, 1.0},
        {"hip spacing", c.hipSpacing, 0.0, c.trunkLength / (c.legs.pairs() - 1)},
        {"leg reach", c.legReach, 0.02, 1.0},
        {"trunk mass", c.trunkMass, 0.5, 50.0},
        // The solver keeps the joints tight for mass ratios up to about ten.
        {"foot mass", c.footMass, 0.01, 0.2 * c.trunkMass},
        {"linear damping", c.linearDamping, 0.0, 100.0},
        {"angular damping", c.angularDamping, 0.0, 100.0},
        {"max leg force", c.maxLegForce, 1.0, 1000.0},
    };
    for (const Check &check : checks)
        if (!inRange(check.value, check.lo, check.hi))
            return std::string(check.name) + " must be in [" + std::to_string(check.lo) + ", " +
                   std::to_string(check.hi) + "]";
    for (int leg = 0; leg < c.legs.count(); ++leg)
        if (!inRange(c.footShift[leg], -c.hipSpacing, c.hipSpacing))
            return "the foot shift of leg " + std::to_string(leg + 1) + " must be within +-" +
                   std::to_string(c.hipSpacing) + " (the hip spacing)";
    return std::nullopt;
}

std::optional<std::string> HexapodWorld::reset(const HexapodConfig &config)
{
    if (auto error = validate(config))
        return error;
    m_config = config;
    build();
    return std::nullopt;
}

void HexapodWorld::reset()
{
    build();
}

std::optional<std::string> HexapodWorld::setStepLength(double metres)
{
    HexapodConfig next = m_config;
    next.stepLength = metres;
    if (auto error = validate(next))
        return error;
    m_config.stepLength = metres;
    return std::nullopt;
}

HexapodConfig HexapodConfig::forLegs(const LegLayout &legs)
{
    HexapodConfig config;
    config.legs = legs;
    config.trunkLength += (legs.pairs() - 3) * config.hipSpacing;
    return config;
}

Point2 HexapodWorld::hipLocal(int leg) const
{
    return hipOf(m_config, leg);
}

Point2 HexapodWorld::neutralLocal(int leg) const
{
    const Point2 hip = hipLocal(leg);
    return {hip.x, hip.y + (hip.y > 0.0 ? m_config.legReach : -m_config.legReach)};
}

Point2 HexapodWorld::toWorld(Point2 local) const
{
    return fromB2(m_trunk->GetWorldPoint(toB2(local)));
}

void HexapodWorld::build()
{
    m_legs = {};
    m_world = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));

    b2BodyDef trunkDef;
    trunkDef.type = b2_dynamicBody;
    trunkDef.position.Set(0.0f, 0.0f);
    trunkDef.angle = 0.0f;
    trunkDef.linearDamping = static_cast<float>(m_config.linearDamping);
    trunkDef.angularDamping = static_cast<float>(m_config.angularDamping);
    trunkDef.allowSleep = false;
    m_trunk = m_world->CreateBody(&trunkDef);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(0.5 * m_config.trunkLength * kScale),
                 static_cast<float>(0.5 * m_config.trunkWidth * kScale));
    b2FixtureDef trunkFixture;
    trunkFixture.shape = &box;
    // The legs' moving mass rides with the trunk.
    const double mass = m_config.trunkMass + legCount() * m_config.footMass;
    trunkFixture.density =
        static_cast<float>(mass / (m_config.trunkLength * m_config.trunkWidth * kScale * kScale));
    trunkFixture.filter.maskBits = 0; // nothing collides: the view is from above
    m_trunk->CreateFixture(&trunkFixture);

    for (int i = 0; i < legCount(); ++i) {
        Leg &leg = m_legs[i];
        const Point2 neutral = neutralLocal(i);
        // The trunk starts at the origin, heading +x; a shifted foot starts at its shift.
        leg.local = {neutral.x + m_config.footShift[i], neutral.y};
        if (!m_config.disabled[i])
            touchDown(i);
    }
    m_report = HexapodReport{};
    m_previousPosition = trunkPosition();
    m_hull.clear();
    m_margin = 0.0;
    m_stable = false;
    measure(0.0); // the support polygon of the initial stance, no totals
}

void HexapodWorld::touchDown(int i)
{
    Leg &leg = m_legs[i];
    if (leg.stance)
        return;
    leg.ground = toWorld(leg.local);
    leg.anchor = leg.local; // no force at touchdown
    leg.stance = true;
    leg.swingElapsed = 0.0;
    leg.swingTime = 0.0;
}

void HexapodWorld::liftOff(int i)
{
    Leg &leg = m_legs[i];
    if (leg.stance)
        leg.local = fromB2(m_trunk->GetLocalPoint(toB2(leg.ground)));
    leg.swingFrom = leg.local;
    leg.stance = false;
    leg.swingElapsed = 0.0;
    leg.swingTime = 0.0;
}

std::optional<std::string> HexapodWorld::setFootShift(int i, double metres)
{
    if (i < 0 || i >= legCount())
        return "no leg " + std::to_string(i + 1) + " on this body";
    HexapodConfig next = m_config;
    next.footShift[i] = metres;
    if (auto error = validate(next))
        return error;
    m_config.footShift[i] = metres;
    return std::nullopt;
}

Point2 HexapodWorld::nominalNeutral(const HexapodConfig &config, int leg)
{
    const Point2 hip = hipOf(config, leg);
    return {hip.x + config.footShift[leg],
            hip.y + (hip.y > 0.0 ? config.legReach : -config.legReach)};
}

void HexapodWorld::setLegEnabled(int i, bool enabled)
{
    if (i < 0 || i >= legCount())
        return;
    m_config.disabled[i] = !enabled;
    if (!enabled)
        liftOff(i); // held in the air at its neutral point; re-enabled, it waits for a trigger
}

void HexapodWorld::step(double dt, const GaitCommand &command)
{
    if (!std::isfinite(dt) || dt <= 0.0)
        return;
    // Touchdowns that are due at the start of this iteration.
    for (int i = 0; i < legCount(); ++i) {
        Leg &leg = m_legs[i];
        if (!leg.stance && legEnabled(i) && leg.swingTime > 0.0 &&
            leg.swingElapsed >= leg.swingTime - 0.5 * dt) {
            touchDown(i);
            ++m_report.steps[i];
        }
    }
    // Swings that start now; a leg already swinging finishes its swing.
    std::array<bool, kMaxLegs> lifted{};
    for (int i = 0; i < legCount(); ++i) {
        Leg &leg = m_legs[i];
        const bool idle = !leg.stance && leg.swingTime <= 0.0; // lifted, waiting
        if (!command.swing[i] || !legEnabled(i) || !(leg.stance || idle))
            continue;
        liftOff(i);
        const double t = command.swingTime[i];
        leg.swingTime = std::isfinite(t) && t > 0.0 ? t : dt;
        lifted[i] = true;
    }
    // Handover: a foot due to land within the next kHandoverIterations lands now when
    // another leg lifts now, so that a lift-off a little earlier than the landing it should
    // follow (learned phases are exact to about one iteration) does not leave two legs in
    // the air at once.
    if (std::find(lifted.begin(), lifted.end(), true) != lifted.end()) {
        for (int i = 0; i < legCount(); ++i) {
            Leg &leg = m_legs[i];
            if (!lifted[i] && !leg.stance && legEnabled(i) && leg.swingTime > 0.0 &&
                leg.swingElapsed >= leg.swingTime - (kHandoverIterations + 0.5) * dt) {
                touchDown(i);
                ++m_report.steps[i];
            }
        }
    }

    const double stanceDuration = command.stanceDuration;
    const double stanceSpeed = std::isfinite(stanceDuration) && stanceDuration > 0.0
                                   ? std::min(m_config.stepLength / stanceDuration, kMaxStanceSpeed)
                                   : 0.0;
    const double posteriorLimit = -0.75 * m_config.stepLength; // PEP plus a little overshoot
    const int substeps =
        std::clamp(static_cast<int>(std::ceil(dt / kMaxSubstep - 1e-9)), 1, kMaxSubsteps);
    const double h = dt / substeps;
    for (int s = 0; s < substeps; ++s) {
        for (int i = 0; i < legCount(); ++i) {
            Leg &leg = m_legs[i];
            const Point2 neutral = neutralLocal(i);
            const double shift = m_config.footShift[i];
            if (leg.stance) {
                // The leg carries its anchor backwards, to the PEP and a little past it.
                const double before = leg.anchor.x;
                leg.anchor.x =
                    std::max(leg.anchor.x - stanceSpeed * h, neutral.x + shift + posteriorLimit);
                leg.anchor.y = neutral.y;
                const b2Vec2 anchor = m_trunk->GetWorldPoint(toB2(leg.anchor));
                const Point2 at = fromB2(anchor);

                // The anchor's own velocity: the trunk's at that point plus the leg's sweep.
                const b2Vec2 sweep = m_trunk->GetWorldVector(
                    b2Vec2(static_cast<float>((leg.anchor.x - before) / h * kScale), 0.0f));
                const Point2 velocity =
                    fromB2(m_trunk->GetLinearVelocityFromWorldPoint(anchor) + sweep);
                Point2 force{kLegStiffness * (leg.ground.x - at.x) - kLegDamping * velocity.x,
                             kLegStiffness * (leg.ground.y - at.y) - kLegDamping * velocity.y};
                const double magnitude = std::hypot(force.x, force.y);
                if (magnitude > m_config.maxLegForce) { // what one leg's drive can exert
                    force.x *= m_config.maxLegForce / magnitude;
                    force.y *= m_config.maxLegForce / magnitude;
                }
                // Box2D forces are in kg dm / s^2.
                m_trunk->ApplyForce(b2Vec2(static_cast<float>(force.x * kScale),
                                           static_cast<float>(force.y * kScale)),
                                    anchor, true);
            } else {
                // Swing: from where it lifted to the AEP, arriving when the swing time is up;
                // a lifted foot waiting for its trigger (or a failed leg) rests at neutral.
                const bool swinging = legEnabled(i) && leg.swingTime > 0.0;
                const Point2 target{
                    neutral.x + shift + (swinging ? 0.5 * m_config.stepLength : 0.0), neutral.y};
                const double remaining = swinging ? leg.swingTime - leg.swingElapsed : 0.0;
                const double step = std::min(1.0, h / std::max(remaining, h));
                const double reach =
                    std::min(1.0, kMaxSwingSpeed * h /
                                      std::max(1e-12, std::hypot(target.x - leg.local.x,
                                                                 target.y - leg.local.y)));
                const double t = std::min(step, reach);
                leg.local.x += t * (target.x - leg.local.x);
                leg.local.y += t * (target.y - leg.local.y);
            }
        }
        m_world->Step(static_cast<float>(h), kVelocityIterations, kPositionIterations);
        for (int i = 0; i < legCount(); ++i) {
            Leg &leg = m_legs[i];
            if (!leg.stance) {
                leg.swingElapsed += h;
                continue;
            }
            // A leg stretches only so far: beyond that its foot slips after the trunk (only
            // absurd periods or steps get there).
            const Point2 at = toWorld(leg.anchor);
            const double stretch = std::hypot(leg.ground.x - at.x, leg.ground.y - at.y);
            const double limit = kMaxStretch * m_config.stepLength;
            if (stretch > limit) {
                leg.ground.x = at.x + (leg.ground.x - at.x) * limit / stretch;
                leg.ground.y = at.y + (leg.ground.y - at.y) * limit / stretch;
            }
        }
    }
    measure(dt);
}

void HexapodWorld::measure(double dt)
{
    const Point2 centre = trunkPosition();
    std::vector<Point2> stanceFeet;
    double nearestFoot = std::numeric_limits<double>::infinity();
    for (int i = 0; i < legCount(); ++i) {
        const Point2 foot = footPosition(i);
        nearestFoot = std::min(nearestFoot, distance(foot, centre));
        if (m_legs[i].stance)
            stanceFeet.push_back(foot);
    }
    m_hull = convexHull(stanceFeet);
    // No foot down: as unstable as the nearest foot is far.
    m_margin = m_hull.empty() ? -nearestFoot : gaitlab::stabilityMargin(m_hull, centre);
    m_stable = gaitlab::staticallyStable(m_hull, centre);
    if (dt <= 0.0)
        return;

    HexapodReport &r = m_report;
    ++r.iterations;
    r.time += dt;
    r.pathLength += distance(centre, m_previousPosition);
    m_previousPosition = centre;
    r.distance = std::hypot(centre.x, centre.y);
    r.forwardDistance = centre.x; // the robot starts at the origin heading +x
    r.speed = r.distance / r.time;
    r.headingDriftDeg = trunkHeading() * 180.0 / kPi;
    r.travelDirectionDeg = r.distance > 0.0 ? std::atan2(centre.y, centre.x) * 180.0 / kPi : 0.0;
    r.minStabilityMargin = r.iterations == 1 ? m_margin : std::min(r.minStabilityMargin, m_margin);
    if (!m_stable)
        r.unstableTime += dt;
    r.unstableFraction = r.unstableTime / r.time;
    for (int i = 0; i < legCount(); ++i) {
        const double before = r.stanceFraction[i] * (r.time - dt);
        r.stanceFraction[i] = (before + (m_legs[i].stance ? dt : 0.0)) / r.time;
    }
    r.maxSwinging = std::max(r.maxSwinging, swingingCount());
}

int HexapodWorld::swingingCount() const
{
    int count = 0;
    for (int i = 0; i < legCount(); ++i)
        count += legEnabled(i) && !m_legs[i].stance ? 1 : 0;
    return count;
}

LegSnapshot HexapodWorld::leg(int i) const
{
    const Leg &leg = m_legs[i];
    LegSnapshot snapshot;
    snapshot.enabled = legEnabled(i);
    snapshot.stance = leg.stance;
    snapshot.hip = hipPosition(i);
    snapshot.foot = footPosition(i);
    snapshot.excursion =
        (leg.stance ? fromB2(m_trunk->GetLocalPoint(toB2(leg.ground))).x : leg.local.x) -
        neutralLocal(i).x;
    snapshot.swingElapsed = leg.swingElapsed;
    snapshot.swingTime = leg.swingTime;
    return snapshot;
}

Point2 HexapodWorld::footPosition(int i) const
{
    const Leg &leg = m_legs[i];
    return leg.stance ? leg.ground : toWorld(leg.local);
}

Point2 HexapodWorld::hipPosition(int i) const
{
    return toWorld(hipLocal(i));
}

Point2 HexapodWorld::anteriorExtreme(int i) const
{
    const Point2 neutral = neutralLocal(i);
    return toWorld({neutral.x + m_config.footShift[i] + 0.5 * m_config.stepLength, neutral.y});
}

Point2 HexapodWorld::posteriorExtreme(int i) const
{
    const Point2 neutral = neutralLocal(i);
    return toWorld({neutral.x + m_config.footShift[i] - 0.5 * m_config.stepLength, neutral.y});
}

Point2 HexapodWorld::trunkPosition() const
{
    return fromB2(m_trunk->GetWorldCenter());
}

double HexapodWorld::trunkHeading() const
{
    return static_cast<double>(m_trunk->GetAngle());
}

Point2 HexapodWorld::trunkVelocity() const
{
    return fromB2(m_trunk->GetLinearVelocity());
}

double HexapodWorld::trunkAngularVelocity() const
{
    return static_cast<double>(m_trunk->GetAngularVelocity());
}

std::vector<Point2> HexapodWorld::trunkOutline() const
{
    const double x = 0.5 * m_config.trunkLength;
    const double y = 0.5 * m_config.trunkWidth;
    return {toWorld({x, y}), toWorld({-x, y}), toWorld({-x, -y}), toWorld({x, -y})};
}

void HexapodWorld::draw(HexapodDraw &draw) const
{
    draw.drawSupportPolygon(m_hull, m_stable);
    draw.drawTrunk(trunkOutline(), trunkPosition(), trunkHeading());
    for (int i = 0; i < legCount(); ++i) {
        draw.drawStepRange(i, anteriorExtreme(i), posteriorExtreme(i));
        draw.drawLeg(i, hipPosition(i), footPosition(i), m_legs[i].stance, legEnabled(i));
        draw.drawFoot(i, footPosition(i), m_legs[i].stance, legEnabled(i));
    }
    draw.drawCentreOfMass(trunkPosition(), m_margin);
}

} // namespace gaitlab
