#include "bodyoptions.h"

#include <QCommandLineParser>

#include "settings.h"

std::optional<std::int64_t> parseCount(const QString &text, std::int64_t min, std::int64_t max)
{
    bool ok = false;
    const qlonglong value = text.toLongLong(&ok);
    if (!ok || value < min || value > max)
        return std::nullopt;
    return value;
}

namespace {} // namespace

QString parseLegsOption(const QCommandLineParser &parser, gaitlab::LegLayout *legs)
{
    const QString name = QStringLiteral("legs");
    if (!parser.isSet(name))
        return QString();
    const auto count = parseCount(parser.value(name), 0, 100);
    if (!count || !gaitlab::LegLayout::validLegCount(static_cast<int>(*count)))
        return QStringLiteral("--legs '%1': %2")
            .arg(parser.value(name), QString::fromStdString(gaitlab::LegLayout::legCountRange()));
    *legs = gaitlab::LegLayout::symmetric(static_cast<int>(*count) / 2);
    return QString();
}

QString parseGaitOption(const QCommandLineParser &parser, const gaitlab::LegLayout &legs,
                        gaitlab::GaitSpec *gait)
{
    const QString option = QStringLiteral("gait");
    if (!parser.isSet(option))
        return QString();
    if (parser.isSet(QStringLiteral("dphi")) || parser.isSet(QStringLiteral("theta")))
        return QStringLiteral("--gait sets dphi and theta; give it or --dphi/--theta");
    const std::string name = parser.value(option).toStdString();
    const auto named = gaitlab::findGait(legs, name);
    if (!named)
        return QStringLiteral("--gait '%1' %2 the %3; its gaits: %4")
            .arg(parser.value(option),
                 gaitlab::isGaitName(name) ? QStringLiteral("does not fit")
                                           : QStringLiteral("is not a gait of"),
                 QString::fromStdString(legs.bodyName()),
                 QString::fromStdString(gaitlab::gaitNames(legs)));
    *gait = *named;
    return QString();
}

std::optional<double> parseThetaValue(const QString &text, QString *error)
{
    const auto value = gaitlab::parseDphi(text.toStdString());
    if (!value || gaitlab::isGaitName(text.toStdString())) {
        *error = QStringLiteral("--theta '%1' is not a number or a pi fraction").arg(text);
        return std::nullopt;
    }
    if (const auto problem = gaitlab::validateTheta(*value)) {
        *error = QString::fromStdString(*problem);
        return std::nullopt;
    }
    return value;
}

QString parseThetaOption(const QCommandLineParser &parser, double *theta)
{
    const QString name = QStringLiteral("theta");
    if (!parser.isSet(name))
        return QString();
    QString error;
    const auto value = parseThetaValue(parser.value(name), &error);
    if (!value)
        return error;
    *theta = *value;
    return QString();
}

QString parseFailureOptions(const QCommandLineParser &parser, const gaitlab::LegLayout &legs,
                            gaitlab::LegMask *failedLegs, std::int64_t *failAt)
{
    gaitlab::LegMask failing;
    for (const QString &leg : parser.values(QStringLiteral("fail-leg"))) {
        const auto number = parseCount(leg, 1, legs.count());
        if (!number)
            return QStringLiteral("--fail-leg '%1' must be a leg number 1-%2 of the %3")
                .arg(leg)
                .arg(legs.count())
                .arg(QString::fromStdString(legs.bodyName()));
        if (failing[static_cast<std::size_t>(*number - 1)])
            return QStringLiteral("--fail-leg %1 is given more than once").arg(leg);
        failing.set(static_cast<std::size_t>(*number - 1));
    }
    if (failing.any() && failing == legs.all())
        return QStringLiteral("--fail-leg: at least one leg must keep working");
    const QString at = QStringLiteral("fail-at");
    std::int64_t iteration = *failAt;
    if (parser.isSet(at)) {
        const auto parsed = parseCount(parser.value(at), 0, 10'000'000'000LL);
        if (!parsed)
            return QStringLiteral("--fail-at '%1' must be a whole number in [0, 1e10]")
                .arg(parser.value(at));
        if (failing.none())
            return QStringLiteral("--fail-at needs at least one --fail-leg");
        iteration = *parsed;
    }
    *failedLegs = failing;
    *failAt = iteration;
    return QString();
}
