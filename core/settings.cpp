#include "settings.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "constants.h"

namespace gaitlab {

const char *methodName(Method method)
{
    return method == Method::Plm ? "plm" : "snm";
}

std::optional<Method> parseMethod(const std::string &text)
{
    if (text == "plm" || text == "PLM")
        return Method::Plm;
    if (text == "snm" || text == "SNM")
        return Method::Snm;
    return std::nullopt;
}

const std::vector<ParameterInfo> &parameterTable()
{
    static const std::vector<ParameterInfo> table{
        {"dt", &Settings::dt, 1e-4, 0.5, "CPG", "Euler step, t = iteration·dt",
         "integration step of every equation"},
        {"tau", &Settings::tau, 0.01, 10.0, "CPG", "Eq. 1-2: τ v' = h(u) − v",
         "adaptation time constant"},
        {"gamma", &Settings::gamma, 0.01, 10.0, "CPG", "Eq. 3-4: γ u' = −u − α h(u') − β v + 1",
         "membrane time constant"},
        {"alpha", &Settings::alpha, 0.0, 10.0, "CPG", "Eq. 3-4: mutual inhibition α",
         "strength of mutual inhibition"},
        {"beta", &Settings::beta, 0.0, 10.0, "CPG", "Eq. 3-4: self inhibition β",
         "strength of adaptation"},
        {"cpg_noise", &Settings::cpgNoise, 0.0, 0.5, "CPG", "y(0) = (0.1, 0, 0, 0) + U(−n, n)",
         "seeded noise on the initial CPG state"},
        {"psi", &Settings::psi, 0.01, 100.0, "Vicinity", "Eq. 25: c = ψ (clip(n/ε) − ½)³",
         "vicinity growth/shrink gain"},
        {"sigma", &Settings::sigma, 0.0, 100.0, "Vicinity", "Eq. 26: ε' = σ c for c < 0",
         "shrinking rate of the vicinity"},
        {"rho", &Settings::rho, 0.0, 100.0, "Vicinity", "Eq. 26: ε' = ρ ε² c for c ≥ 0",
         "growth rate of the vicinity"},
        {"eps0", &Settings::eps0, 1e-3, 10.0, "Vicinity", "initial ε (E4)",
         "initial vicinity radius"},
        {"eta0", &Settings::eta0, 0.0, 100.0, "Learning rate", "η(t) = η₀ / (1 + t/τ_η)",
         "initial learning rate"},
        {"tau_eta", &Settings::tauEta, 1.0, 1e6, "Learning rate", "η(t) = η₀ / (1 + t/τ_η)",
         "decay time of the learning rate (E3)"},
        {"mu", &Settings::mu, 0.0, 100.0, "PLM phase", "Eq. 36-38: m' = μ (…)",
         "speed of the phase weights m_i"},
        {"contralateral", &Settings::contralateral, 0.0, 5.0, "PLM phase",
         "Eq. 36-38: factor on d_k c_k", "strength of the left/right repulsion"},
        {"eps_sig", &Settings::epsSig, 0.1, 100.0, "PLM signal", "Eq. 44: s = exp(−ε‖y − w_sig‖²)",
         "sharpness of the training signal"},
        {"sig_threshold", &Settings::sigThreshold, 0.0, 0.999, "PLM signal",
         "Eq. 45: ŝ = clip((s − 0.9)·10)", "level above which ŝ rises"},
        {"sig_gain", &Settings::sigGain, 1.0, 1000.0, "PLM signal",
         "Eq. 45: ŝ = clip((s − 0.9)·10)", "slope of ŝ"},
        {"kappa", &Settings::kappa, 0.0, 1.0, "PLM phase learner", "Eq. 47: a := a − κ p(t⁻)",
         "learning rate of the phase speed a"},
        {"a0", &Settings::a0, -10.0, -1e-3, "PLM phase learner", "a at the first reset (E2)",
         "initial phase speed"},
        {"eps_phase", &Settings::epsPhase, 0.1, 1000.0, "PLM cycle weights",
         "Eq. 49: p_i^m = exp(−ε g(m_i − φ̂)²)", "width of the phase gate"},
        {"eps_out", &Settings::epsOut, 0.1, 1000.0, "Readout", "p_i = exp(−ε_out ‖y − w_i‖²) (E7)",
         "sharpness of the output pulses"},
    };
    return table;
}

const ParameterInfo *findParameter(const std::string &key)
{
    for (const ParameterInfo &info : parameterTable())
        if (key == info.key)
            return &info;
    return nullptr;
}

std::string formatNumber(double value)
{
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    return std::string(buffer, end);
}

std::string formatRange(const ParameterInfo &info)
{
    std::ostringstream out;
    out << "[" << info.min << ", " << info.max << "]";
    return out.str();
}

std::optional<std::string> validate(const Settings &settings)
{
    for (const ParameterInfo &info : parameterTable()) {
        const double value = settings.*info.field;
        if (!std::isfinite(value) || value < info.min || value > info.max) {
            std::ostringstream out;
            out << info.key << " = " << formatNumber(value) << " is outside the allowed range "
                << formatRange(info);
            return out.str();
        }
    }
    return std::nullopt;
}

std::optional<std::string> validateDphi(double dphi)
{
    if (!std::isfinite(dphi) || dphi <= 0.0 || dphi > kPi) {
        std::ostringstream out;
        out << "dphi = " << formatNumber(dphi) << " is outside the allowed range (0, pi]";
        return out.str();
    }
    return std::nullopt;
}

// std::from_chars, not strtod: a number reads the same whatever the locale (a Qt program sets
// LC_ALL from the environment, and strtod would then want "0,02" under a German locale).
std::optional<double> parseNumber(const std::string &text)
{
    const char *first = text.data();
    const char *last = text.data() + text.size();
    if (first != last && *first == '+')
        ++first; // strtod took a leading plus; keep accepting it
    double value = 0.0;
    const auto [end, error] = std::from_chars(first, last, value);
    if (first == last || end != last)
        return std::nullopt;
    if (error == std::errc::result_out_of_range) { // say it is out of range, not "not a number"
        const bool negative = *first == '-';
        if (underflows(text))
            return negative ? -0.0 : 0.0;
        return negative ? -HUGE_VAL : HUGE_VAL;
    }
    if (error != std::errc())
        return std::nullopt;
    return value;
}

bool underflows(const std::string &text)
{
    // The decimal exponent of the first non-zero digit: negative and out of range is tiny.
    std::size_t i = text.find_first_not_of("+-");
    if (i == std::string::npos)
        return false;
    long long position = 0; // of the first non-zero digit, relative to the decimal point
    bool seenPoint = false, seenDigit = false, nonZero = false;
    long long digitsBeforePoint = 0, zerosAfterPoint = 0;
    for (; i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.');
         ++i) {
        if (text[i] == '.') {
            seenPoint = true;
            continue;
        }
        seenDigit = true;
        if (!seenPoint && (nonZero || text[i] != '0'))
            ++digitsBeforePoint;
        if (text[i] != '0')
            nonZero = true;
        else if (seenPoint && !nonZero)
            ++zerosAfterPoint;
    }
    if (!seenDigit || !nonZero)
        return false;
    position = digitsBeforePoint > 0 ? digitsBeforePoint : -zerosAfterPoint;
    long long exponent = 0;
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        const char *begin = text.data() + i + 1;
        if (*begin == '+')
            ++begin;
        const auto [end, error] = std::from_chars(begin, text.data() + text.size(), exponent);
        if (error == std::errc::result_out_of_range)
            return *begin == '-';
        if (error != std::errc() || end != text.data() + text.size())
            return false;
    }
    // Below about 4.9e-324 a double is zero; overflow is far above this.
    return position + exponent < -300;
}

std::optional<double> parseDphi(const std::string &text)
{
    if (text == "wave")
        return kPi / 3.0;
    if (text == "transition")
        return 2.0 * kPi / 3.0;
    if (text == "tripod")
        return kPi;
    const auto piAt = text.find("pi");
    if (piAt == std::string::npos)
        return parseNumber(text);
    // [factor[*]]pi[/divisor]
    std::string factorText = text.substr(0, piAt);
    if (!factorText.empty() && factorText.back() == '*')
        factorText.pop_back();
    double factor = 1.0;
    if (!factorText.empty()) {
        const auto parsed = parseNumber(factorText);
        if (!parsed)
            return std::nullopt;
        factor = *parsed;
    }
    const std::string rest = text.substr(piAt + 2);
    double divisor = 1.0;
    if (!rest.empty()) {
        if (rest.front() != '/')
            return std::nullopt;
        const auto parsed = parseNumber(rest.substr(1));
        if (!parsed || *parsed == 0.0)
            return std::nullopt;
        divisor = *parsed;
    }
    // 3pi/3 is pi; the arithmetic may land an ulp above, which the range would refuse.
    const double value = factor * kPi / divisor;
    return std::abs(value - kPi) <= 4.0 * std::numeric_limits<double>::epsilon() ? kPi : value;
}

} // namespace gaitlab
