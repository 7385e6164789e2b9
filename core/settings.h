#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gaitlab {

enum class Method
{
    Plm,
    Snm
};

const char *methodName(Method method);
std::optional<Method> parseMethod(const std::string &text);

// Every hyperparameter of the CPG and both learners, with the SPEC defaults.
struct Settings
{
    // Matsuoka CPG (SPEC §2).
    double dt = 0.01;
    double tau = 0.5;
    double gamma = 0.25;
    double alpha = 2.5;
    double beta = 2.5;
    double cpgNoise = 0.0; // half-width of seeded noise added to the initial CPG state
    // Dynamic vicinity (SPEC §4).
    double psi = 8.0;
    double sigma = 10.0;
    double rho = 0.25;
    double eps0 = 0.5;
    // Learning rate eta(t) = eta0 / (1 + t / tauEta) (E3).
    double eta0 = 1.0;
    double tauEta = 1000.0;
    // PLM (SPEC §6).
    double mu = 5.0;
    double contralateral = 1.0;
    double epsSig = 8.0;
    double sigThreshold = 0.9;
    double sigGain = 10.0;
    double kappa = 0.02;
    double a0 = -0.4;
    double epsPhase = 24.0;
    // Readout (SPEC §7, E7).
    double epsOut = 8.0;
};

// One row per hyperparameter: the single table the CLI's --set, the GUI's sliders, the
// session files and validation all read.
struct ParameterInfo
{
    const char *key;
    double Settings::*field;
    double min;
    double max;
    const char *group;
    const char *equation;
    const char *description;
};

const std::vector<ParameterInfo> &parameterTable();
const ParameterInfo *findParameter(const std::string &key);

// Empty when every field is finite and inside its range; otherwise a message naming the
// first offending field and its allowed range.
std::optional<std::string> validate(const Settings &settings);

// Δφ must be finite and in (0, pi].
std::optional<std::string> validateDphi(double dphi);

// Parses "1.047", "pi/3", "2pi/3", "2*pi/3", "pi", "wave", "transition" or "tripod".
std::optional<double> parseDphi(const std::string &text);

// Parses a whole-string finite or non-finite double ("nan" parses, so validation can name it).
// Too large a magnitude gives +-inf (refused as out of range), too small one +-0.
std::optional<double> parseNumber(const std::string &text);
// Whether text is a number whose magnitude is too small for a double (1e-400): parseNumber
// makes it 0, which a message should not call the user's value.
bool underflows(const std::string &text);

// The shortest text that reads back as value: 0.50000001, never a rounded 0.5.
std::string formatNumber(double value);

std::string formatRange(const ParameterInfo &info);

} // namespace gaitlab
