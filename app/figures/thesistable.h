#pragma once

#include <vector>

#include <QString>

// Thesis Table 6 measured again: seconds for N independent CPG + learner instances over 20000
// iterations with the batch engine (as `gaitlab-cli bench`, one thread), beside the thesis's
// Python times, for N = 4 ... 64 and N = 1024.
class ThesisTable
{
public:
    struct Row
    {
        int instances = 0;
        double plmSeconds = 0.0;
        double snmSeconds = 0.0;
        double thesisPlm = -1.0; // -1: the thesis did not run this N
        double thesisSnm = -1.0;
    };

    // Best of `repeats` runs for each N up to 64, one run for 1024.
    static std::vector<Row> measure(int iterations = 20000, int repeats = 3);
    static QString csv(const std::vector<Row> &rows, int iterations = 20000);
    static QString markdown(const std::vector<Row> &rows, int iterations = 20000);
};
