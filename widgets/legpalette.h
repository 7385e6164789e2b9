#pragma once

#include <QColor>
#include <QString>

#include "leglayout.h"

// The one leg palette of every view (SPEC §1): leg i of the thesis is index i - 1. Legs 7-8
// of an octopod continue the same (Tableau 10) family.
class LegPalette
{
public:
    static QColor color(int leg)
    {
        static const QColor colors[gaitlab::kMaxLegs] = {
            QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c),
            QColor(0xd6, 0x27, 0x28), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
            QColor(0xe3, 0x77, 0xc2), QColor(0x17, 0xbe, 0xcf)};
        return colors[leg];
    }

    // "1 front left" style label, numbered as in the thesis.
    static QString label(const gaitlab::LegLayout &legs, int leg)
    {
        return QStringLiteral("%1 %2").arg(leg + 1).arg(QString::fromStdString(legs.name(leg)));
    }

    static QString shortLabel(const gaitlab::LegLayout &legs, int leg)
    {
        return QString::fromStdString(legs.shortName(leg));
    }
};
