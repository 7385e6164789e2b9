// Fuzz target for parseCliArguments: the input is split at newlines into arguments. Beyond
// "no crash, no sanitizer report": every call yields exactly one of arguments, an error or
// help, and accepted arguments hold only values the commands can run with.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "cliarguments.h"

namespace {

[[noreturn]] void violated(const char *property, const QStringList &arguments)
{
    std::fprintf(stderr, "fuzz_cliarguments: %s\n%s\n", property,
                 qPrintable(arguments.join(QStringLiteral(" | "))));
    std::abort();
}

bool acceptable(const CliArguments &a)
{
    const bool sweep = a.command == QStringLiteral("sweep");
    return QStringList{"learn", "walk", "bench", "sweep"}.contains(a.command) &&
           !gaitlab::validate(a.settings) && (sweep || !gaitlab::validateDphi(a.dphi)) &&
           (!sweep || (!gaitlab::validateDphi(a.dphiFrom) && !gaitlab::validateDphi(a.dphiTo) &&
                       std::isfinite(a.dphiStep) && a.dphiStep > 0.0 && a.dphiTo >= a.dphiFrom)) &&
           a.seedFrom <= a.seedTo && a.iterations >= 0 && a.iterations <= 10'000'000'000LL &&
           a.every >= 1 && a.cpgs >= 1 && a.cpgs <= 1'000'000 && a.threads >= 1 &&
           a.threads <= 256 && std::isfinite(a.seconds) && a.seconds >= 0.0 && a.seconds <= 1e6 &&
           (a.stepLength == 0.0 || (a.stepLength >= 0.005 && a.stepLength <= 0.1)) &&
           a.checkEvery >= 1 &&
           // Issue 10: no accepted bench or sweep asks for more than the work limit.
           (a.command != QStringLiteral("bench") ||
            static_cast<double>(a.cpgs) * static_cast<double>(a.iterations) <=
                static_cast<double>(kMaxCliWork)) &&
           (!sweep || static_cast<double>(a.seedTo - a.seedFrom + 1) *
                              std::floor((a.dphiTo - a.dphiFrom) / a.dphiStep + 1.0 + 1e-9) *
                              std::floor((a.thetaTo - a.thetaFrom) / a.thetaStep + 1.0 + 1e-9) *
                              static_cast<double>(a.iterations) <=
                          static_cast<double>(kMaxCliWork)) &&
           // SPEC §12: a body of 4, 6 or 8 legs, theta in [0, 2pi), failed legs of the body
           // with at least one left.
           gaitlab::LegLayout::validLegCount(a.legs.count()) &&
           (sweep || !gaitlab::validateTheta(a.theta)) &&
           (!sweep || (!gaitlab::validateTheta(a.thetaFrom) && !gaitlab::validateTheta(a.thetaTo) &&
                       a.thetaStep > 0.0)) &&
           (a.failedLegs & ~a.legs.all()).none() &&
           (a.failedLegs.none() || a.failedLegs != a.legs.all()) && a.failAt >= 0;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QString text =
        QString::fromUtf8(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    const QStringList arguments = text.isEmpty() ? QStringList() : text.split(QLatin1Char('\n'));
    const CliParseResult result = parseCliArguments(arguments);
    const int outcomes = int(result.arguments.has_value()) + int(!result.error.isEmpty()) +
                         int(!result.helpText.isEmpty());
    if (outcomes != 1)
        violated("not exactly one of arguments, error, help", arguments);
    if (result.arguments && !acceptable(*result.arguments))
        violated("accepted a value outside its range", arguments);
    if (parseCliArguments(arguments).error != result.error)
        violated("parsing is not deterministic", arguments);
    return 0;
}
