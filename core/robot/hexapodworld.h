#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gaitdriver.h"
#include "hexapoddraw.h"
#include "leglayout.h"

class b2Body;
class b2World;

namespace gaitlab {

// The robot and its options. Lengths in metres, masses in kilograms, PhantomX-like. The body
// has 2k legs (SPEC §12): the pairs are hipSpacing apart along the trunk, centred on it.
struct HexapodConfig
{
    LegLayout legs = LegLayout::hexapod();
    double stepLength = 0.05; // foot travel AEP -> PEP along the trunk, [0.005, 0.1]
    double trunkLength = 0.2; // along x (forLegs() lengthens it for more pairs)
    double trunkWidth = 0.12; // along y
    double hipSpacing = 0.08; // between neighbouring pairs of hips
    double legReach = 0.1;    // neutral foot this far sideways from its hip
    double trunkMass = 2.0;
    double footMass = 0.15;                // a leg's moving mass, lumped at the foot
    double linearDamping = 4.0;            // 1/s, ground friction of the trunk
    double angularDamping = 4.0;           // 1/s
    double maxLegForce = 50.0;             // N, what one leg's drive can exert along the trunk
    std::array<bool, kMaxLegs> disabled{}; // a disabled leg never touches down
    // Each foot's neutral point moved along the trunk from its hip, m (+ forwards): how a
    // robot that lost a leg spreads the others into the gap (gaitadaptation.h).
    std::array<double, kMaxLegs> footShift{};

    // The default robot with a trunk sized for the body: 0.2 m for six legs, one hip
    // spacing more or less per pair.
    static HexapodConfig forLegs(const LegLayout &legs);
};

// Running totals since the last reset (SPEC §8).
struct HexapodReport
{
    std::int64_t iterations = 0;
    double time = 0.0;               // simulated seconds
    double distance = 0.0;           // straight-line displacement of the centre of mass, m
    double forwardDistance = 0.0;    // its component along the initial heading, m
    double pathLength = 0.0;         // length of the centre of mass's path, m
    double speed = 0.0;              // distance / time, m/s
    double headingDriftDeg = 0.0;    // trunk heading minus the initial heading, degrees
    double travelDirectionDeg = 0.0; // direction of the displacement vs the initial heading
    double minStabilityMargin = 0.0; // m, negative when it was ever statically unstable
    double unstableTime = 0.0;       // seconds statically unstable
    double unstableFraction = 0.0;   // unstableTime / time
    std::array<std::int64_t, kMaxLegs> steps{};    // completed swings (touchdowns) per leg
    std::array<double, kMaxLegs> stanceFraction{}; // share of time each foot was down
    int maxSwinging = 0;                           // most legs in swing at once
};

struct LegSnapshot
{
    bool enabled = true;
    bool stance = true;
    Point2 hip;             // world, m
    Point2 foot;            // world, m
    double excursion = 0.0; // foot along the trunk from its neutral point, m (+ forwards)
    double swingElapsed = 0.0;
    double swingTime = 0.0;
};

// The top-down robot (SPEC §8, any body of §12): a zero-gravity b2World seen from above. The
// trunk is a dynamic body (the legs' mass lumped into it) whose damping stands in for ground
// friction. A stance foot stays at its touchdown point on the ground; its leg moves the
// foot's anchor on the trunk backwards at stepLength / stanceDuration and a stiff
// spring-damper between anchor and foot pushes the trunk forwards. The legs' forces need not
// balance: with a leg lost, the drag at the centre of mass acts off the centre of the pushing
// legs and the trunk turns, as a real robot does; an intact robot's turns cancel over a cycle.
// A swing foot moves with the trunk to the anterior extreme position (AEP), arriving when its
// swing time is up. The trunk is never placed by hand after it is created.
//
// Box2D runs in decimetres (1 unit = 0.1 m) with substeps of at most 5 ms; everything
// outside this class is in metres. Same configuration and commands, same bits.
class HexapodWorld
{
public:
    explicit HexapodWorld(const HexapodConfig &config = {});
    ~HexapodWorld();
    HexapodWorld(const HexapodWorld &) = delete;
    HexapodWorld &operator=(const HexapodWorld &) = delete;

    // Empty when valid; else a message naming the first bad field.
    static std::optional<std::string> validate(const HexapodConfig &config);

    const HexapodConfig &config() const { return m_config; }
    const LegLayout &legs() const { return m_config.legs; }
    int legCount() const { return m_config.legs.count(); }
    // Rebuilds the robot at the origin, heading +x, every enabled foot down at its neutral
    // point, totals cleared. A refused configuration changes nothing and returns the reason.
    std::optional<std::string> reset(const HexapodConfig &config);
    void reset();
    // Take effect on the next step and the next touchdown respectively.
    std::optional<std::string> setStepLength(double metres);
    void setLegEnabled(int leg, bool enabled); // a disabled leg lifts at once
    // Moves a foot's neutral point along the trunk; the foot gets there on its next swing.
    std::optional<std::string> setFootShift(int leg, double metres);

    // Where a foot stands at the middle of its stance, in trunk coordinates (the centre of
    // mass at the origin, heading +x), its shift included: what a gait is planned on.
    static Point2 nominalNeutral(const HexapodConfig &config, int leg);

    // Advances dt seconds: touchdowns that are due, then the swings the command starts,
    // then the physics, then the totals.
    void step(double dt, const GaitCommand &command);

    // State after the last step.
    double time() const { return m_report.time; }
    std::int64_t iteration() const { return m_report.iterations; }
    bool inStance(int leg) const { return m_legs[leg].stance; }
    bool legEnabled(int leg) const { return !m_config.disabled[leg]; }
    int swingingCount() const;
    LegSnapshot leg(int leg) const;
    Point2 footPosition(int leg) const;
    Point2 hipPosition(int leg) const;
    Point2 anteriorExtreme(int leg) const;  // AEP in world coordinates
    Point2 posteriorExtreme(int leg) const; // PEP
    Point2 trunkPosition() const;           // centre of mass
    double trunkHeading() const;            // radians, counter-clockwise from +x
    Point2 trunkVelocity() const;           // m/s
    double trunkAngularVelocity() const;
    std::vector<Point2> trunkOutline() const;
    std::vector<Point2> supportPolygon() const { return m_hull; }
    double stabilityMargin() const { return m_margin; }
    bool staticallyStable() const { return m_stable; }
    const HexapodReport &report() const { return m_report; }

    void draw(HexapodDraw &draw) const;

private:
    // A leg is a force element, not a joint: in stance a spring-damper pulls the trunk's
    // anchor point for the foot (which the leg moves backwards along the trunk) towards the
    // foot's ground point, so the trunk is pushed forwards and can yaw when the forces are
    // not balanced (a lost leg); in swing the foot moves with the trunk to its AEP.
    struct Leg
    {
        bool stance = false;
        Point2 ground;    // world, the touchdown point while in stance
        Point2 local;     // trunk frame, the foot while in swing
        Point2 anchor;    // trunk frame, where the leg holds the foot in stance
        Point2 swingFrom; // trunk frame, the foot at lift-off
        double swingElapsed = 0.0;
        double swingTime = 0.0;
    };

    void build();
    void touchDown(int leg);
    void liftOff(int leg);
    Point2 neutralLocal(int leg) const; // neutral foot point in trunk coordinates, m
    Point2 hipLocal(int leg) const;
    Point2 toWorld(Point2 local) const;
    void measure(double dt);

    HexapodConfig m_config;
    std::unique_ptr<b2World> m_world;
    b2Body *m_trunk = nullptr;
    std::array<Leg, kMaxLegs> m_legs{};
    std::vector<Point2> m_hull;
    double m_margin = 0.0;
    bool m_stable = false;
    Point2 m_previousPosition;
    HexapodReport m_report;
};

} // namespace gaitlab
