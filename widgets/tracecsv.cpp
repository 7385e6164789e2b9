#include "tracecsv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

using namespace gaitlab;

std::string TraceCsv::number(double value)
{
    if (!std::isfinite(value))
        return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string TraceCsv::time(double time, double dt)
{
    // The decimals of dt as written in its shortest form ("0.01" has 2, "5e-05" has 5).
    const std::string step = number(dt);
    int decimals = 0;
    if (const auto e = step.find('e'); e != std::string::npos) {
        const auto dot = step.find('.');
        const int mantissa = dot == std::string::npos || dot > e ? 0 : int(e - dot - 1);
        decimals = mantissa - std::stoi(step.substr(e + 1));
    } else if (const auto dot = step.find('.'); dot != std::string::npos) {
        decimals = int(step.size() - dot - 1);
    }
    decimals = std::clamp(decimals, 0, 12);
    char buffer[64];
    const auto result =
        std::to_chars(buffer, buffer + sizeof buffer, time, std::chars_format::fixed, decimals);
    return result.ec == std::errc() ? std::string(buffer, result.ptr) : number(time);
}

std::string TraceCsv::header(Method method, int legCount)
{
    const bool plm = method == Method::Plm;
    std::string header = "iteration,time,eta,u1,u2,v1,v2";
    for (int leg = 1; leg <= legCount; ++leg)
        for (const char *dim : {"u1", "u2", "v1", "v2"})
            header += ",w" + std::to_string(leg) + "_" + dim;
    for (int leg = 1; leg <= legCount; ++leg)
        header += (plm ? ",m" : ",eps") + std::to_string(leg);
    for (int leg = 1; leg <= legCount; ++leg)
        header += ",pulse" + std::to_string(leg);
    if (plm)
        header += ",wsig_u1,wsig_u2,wsig_v1,wsig_v2,eps_sig,s,s_hat,p,a,phi_hat,started,resets";
    return header;
}

std::string TraceCsv::row(const LearnerState &state, double dt)
{
    const bool plm = state.method == Method::Plm;
    std::string row = std::to_string(state.iteration);
    const auto add = [&row](double value) {
        row += ',';
        row += number(value);
    };
    row += ',';
    row += time(state.time, dt);
    add(state.eta);
    for (double v : state.y)
        add(v);
    const int legs = state.legCount;
    for (int leg = 0; leg < legs; ++leg)
        for (double v : state.w[leg])
            add(v);
    for (int leg = 0; leg < legs; ++leg)
        add(plm ? state.m[leg] : state.eps[leg]);
    for (int leg = 0; leg < legs; ++leg)
        add(state.pulses[leg]);
    if (plm) {
        for (double v : state.wSig)
            add(v);
        for (double v : {state.epsSig, state.s, state.sHat, state.p, state.a, state.phiHat})
            add(v);
        row += state.started ? ",1," : ",0,";
        row += std::to_string(state.resets);
    }
    return row;
}
