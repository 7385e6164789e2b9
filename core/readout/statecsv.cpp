#include "statecsv.h"

#include <cstdio>

namespace gaitlab {

namespace {

void appendNumber(std::string &out, double value)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, ",%.17g", value);
    out += buffer;
}

} // namespace

std::string stateCsvHeader(int legCount)
{
    std::string header = "iteration,time,eta,u1,u2,v1,v2";
    for (int leg = 1; leg <= legCount; ++leg)
        for (const char *dim : {"u1", "u2", "v1", "v2"})
            header += ",w" + std::to_string(leg) + "_" + dim;
    for (int leg = 1; leg <= legCount; ++leg)
        header += ",eps" + std::to_string(leg);
    for (int leg = 1; leg <= legCount; ++leg)
        header += ",m" + std::to_string(leg);
    for (int leg = 1; leg <= legCount; ++leg)
        header += ",pulse" + std::to_string(leg);
    header += ",wsig_u1,wsig_u2,wsig_v1,wsig_v2,eps_sig,s,s_hat,p,a,phi_hat,started,resets";
    return header;
}

std::string stateCsvRow(const LearnerState &state)
{
    std::string row = std::to_string(state.iteration);
    appendNumber(row, state.time);
    appendNumber(row, state.eta);
    for (double v : state.y)
        appendNumber(row, v);
    const int legs = state.legCount;
    for (int leg = 0; leg < legs; ++leg)
        for (double v : state.w[leg])
            appendNumber(row, v);
    for (int leg = 0; leg < legs; ++leg)
        appendNumber(row, state.eps[leg]);
    for (int leg = 0; leg < legs; ++leg)
        appendNumber(row, state.m[leg]);
    for (int leg = 0; leg < legs; ++leg)
        appendNumber(row, state.pulses[leg]);
    for (double v : state.wSig)
        appendNumber(row, v);
    for (double v : {state.epsSig, state.s, state.sHat, state.p, state.a, state.phiHat})
        appendNumber(row, v);
    row += state.started ? ",1," : ",0,";
    row += std::to_string(state.resets);
    return row;
}

} // namespace gaitlab
