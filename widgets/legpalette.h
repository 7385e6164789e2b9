#pragma once

#include <QColor>
#include <QString>

#include "legs.h"

// The one leg palette of every view (SPEC §1): leg i of the thesis is index i - 1.
class LegPalette
{
public:
    static QColor color(int leg)
    {
        static const QColor colors[gaitlab::kLegCount] = {
            QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c),
            QColor(0xd6, 0x27, 0x28), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b)};
        return colors[leg];
    }

    // "L1 front left" style label, numbered as in the thesis (1-6).
    static QString label(int leg)
    {
        return QStringLiteral("%1 %2").arg(leg + 1).arg(
            QString::fromLatin1(gaitlab::legTable()[leg].name));
    }

    static QString shortLabel(int leg)
    {
        return QString::fromLatin1(gaitlab::legTable()[leg].shortName);
    }
};
