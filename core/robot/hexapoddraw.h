#pragma once

#include <vector>

namespace gaitlab {

// A point or vector of the top-down hexapod world, in metres. World frame: x is the
// initial walking direction (forwards), y points to the robot's left, angles are
// counter-clockwise in radians. A view that wants "forwards = up" rotates by +90 degrees.
struct Point2
{
    double x = 0.0;
    double y = 0.0;
};

// The seam between the hexapod simulation and whatever draws it, in the manner of b2Draw:
// HexapodWorld::draw(HexapodDraw &) calls these in the order below, once per frame, with
// world coordinates in metres. The core knows nothing of painting; a view implements this
// (widgets/hexapodview with QPainter, a test with a recorder).
//
// Call order of one draw(): drawSupportPolygon, drawTrunk, then for each leg 0..5
// drawStepRange, drawLeg, drawFoot, and last drawCentreOfMass. Leg indices are 0-based
// (leg i of SPEC §1 is index i-1); colours per leg are the view's business (SPEC §1).
class HexapodDraw
{
public:
    virtual ~HexapodDraw() = default;

    // The convex hull of the stance feet, counter-clockwise, 0..6 points (fewer than 3 is a
    // point or a segment: the robot is then statically unstable). stable is false when the
    // centre of mass lies outside (or the hull is degenerate).
    virtual void drawSupportPolygon(const std::vector<Point2> &hull, bool stable) = 0;

    // The trunk outline, four corners counter-clockwise, plus its centre and heading.
    virtual void drawTrunk(const std::vector<Point2> &outline, Point2 centre, double heading) = 0;

    // The leg as a line from its hip (fixed on the trunk) to its foot. enabled is false for a
    // disabled leg (its foot never touches down).
    virtual void drawLeg(int leg, Point2 hip, Point2 foot, bool stance, bool enabled) = 0;

    // The foot; stance: held to the ground at its touchdown point, else swinging.
    virtual void drawFoot(int leg, Point2 foot, bool stance, bool enabled) = 0;

    // The leg's working range along the trunk: anterior and posterior extreme positions of
    // its foot (AEP, PEP) in world coordinates. Optional.
    virtual void drawStepRange(int leg, Point2 anterior, Point2 posterior)
    {
        (void)leg;
        (void)anterior;
        (void)posterior;
    }

    // The trunk's centre of mass and its static stability margin in metres (SPEC §8: signed
    // distance to the support polygon's boundary, negative outside).
    virtual void drawCentreOfMass(Point2 centre, double margin) = 0;
};

} // namespace gaitlab
