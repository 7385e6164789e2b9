#pragma once

#include <QColor>
#include <QScatterSeries>
#include <QString>

#include "leglayout.h"

// The one leg palette of every view, for up to eight legs: leg i of the thesis is index
// i - 1. Okabe & Ito's colour-blind-safe set (Color Universal Design, 2002): under simulated
// deuteranopia, protanopia and tritanopia every pair of the eight stays at least 16 CIELAB
// units apart (tst_legpalette checks it), where the former Tableau colours came within 5.
// Colour never carries a leg alone: every marker also has its leg's label (LegLayout's
// short name, L1 … R4) or its side's shape (left: circle, right: diamond).
class LegPalette
{
public:
    static QColor color(int leg)
    {
        static const QColor colors[gaitlab::kMaxLegs] = {
            QColor(0x00, 0x72, 0xb2), // blue
            QColor(0xe6, 0x9f, 0x00), // orange
            QColor(0x00, 0x9e, 0x73), // bluish green
            QColor(0xd5, 0x5e, 0x00), // vermillion
            QColor(0xcc, 0x79, 0xa7), // reddish purple
            QColor(0x56, 0xb4, 0xe9), // sky blue
            QColor(0xf0, 0xe4, 0x42), // yellow
            QColor(0x00, 0x00, 0x00)  // black
        };
        return colors[leg];
    }

    // A text colour that reads on color(leg).
    static QColor textColor(int leg)
    {
        return color(leg).lightnessF() > 0.55 ? QColor(0x20, 0x20, 0x20) : QColor(Qt::white);
    }

    // Odd legs (index 0, 2, …) are left legs (SPEC §12): circles; right legs: diamonds.
    static QScatterSeries::MarkerShape markerShape(int leg)
    {
        return leg % 2 == 0 ? QScatterSeries::MarkerShapeCircle
                            : QScatterSeries::MarkerShapeRotatedRectangle;
    }

    // "1 front left" style label, numbered as in the thesis.
    static QString label(const gaitlab::LegLayout &legs, int leg)
    {
        return QStringLiteral("%1 %2").arg(leg + 1).arg(QString::fromStdString(legs.name(leg)));
    }

    // "L1", "R3": the label a marker carries.
    static QString shortLabel(const gaitlab::LegLayout &legs, int leg)
    {
        return QString::fromStdString(legs.shortName(leg));
    }
};
