#include "thesistable.h"

#include <algorithm>
#include <chrono>
#include <numeric>

#include "batchrunner.h"
#include "constants.h"

namespace {

double timeBatch(gaitlab::Method method, int instances, int iterations)
{
    std::vector<std::uint64_t> seeds(static_cast<std::size_t>(instances));
    std::iota(seeds.begin(), seeds.end(), std::uint64_t(1));
    gaitlab::BatchRunner runner(method, gaitlab::Settings{}, 2.0 * gaitlab::kPi / 3.0, seeds, 1);
    const auto start = std::chrono::steady_clock::now();
    runner.run(iterations);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

QString seconds(double value)
{
    return value < 0.0 ? QString() : QString::number(value, 'f', value < 1.0 ? 4 : 3);
}

QString ratio(double thesis, double ours)
{
    return thesis < 0.0 || ours <= 0.0 ? QString() : QString::number(thesis / ours, 'f', 0);
}

QString nsPerStep(double secondsTaken, int instances, int iterations)
{
    return QString::number(secondsTaken * 1e9 / (double(instances) * iterations), 'f', 1);
}

} // namespace

std::vector<ThesisTable::Row> ThesisTable::measure(int iterations, int repeats)
{
    // Thesis Table 6 (means of ten runs, Python).
    const std::vector<Row> thesis = {{4, 0, 0, 9.425, 27.434},    {8, 0, 0, 9.702, 49.792},
                                     {16, 0, 0, 9.886, 92.849},   {32, 0, 0, 10.582, 179.184},
                                     {64, 0, 0, 11.329, 351.325}, {1024, 0, 0, -1.0, -1.0}};
    std::vector<Row> rows;
    for (Row row : thesis) {
        const int runs = row.instances > 64 ? 1 : std::max(1, repeats);
        row.plmSeconds = row.snmSeconds = 1e300;
        for (int r = 0; r < runs; ++r) {
            row.plmSeconds = std::min(row.plmSeconds,
                                      timeBatch(gaitlab::Method::Plm, row.instances, iterations));
            row.snmSeconds = std::min(row.snmSeconds,
                                      timeBatch(gaitlab::Method::Snm, row.instances, iterations));
        }
        rows.push_back(row);
    }
    return rows;
}

QString ThesisTable::csv(const std::vector<Row> &rows, int iterations)
{
    QString text = QStringLiteral("cpgs,iterations,plm_s,plm_ns_per_step,thesis_plm_s,plm_speedup,"
                                  "snm_s,snm_ns_per_step,thesis_snm_s,snm_speedup\n");
    for (const Row &row : rows)
        text +=
            QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8,%9,%10\n")
                .arg(row.instances)
                .arg(iterations)
                .arg(seconds(row.plmSeconds), nsPerStep(row.plmSeconds, row.instances, iterations),
                     seconds(row.thesisPlm), ratio(row.thesisPlm, row.plmSeconds),
                     seconds(row.snmSeconds), nsPerStep(row.snmSeconds, row.instances, iterations),
                     seconds(row.thesisSnm), ratio(row.thesisSnm, row.snmSeconds));
    return text;
}

QString ThesisTable::markdown(const std::vector<Row> &rows, int iterations)
{
    QString text =
        QStringLiteral("# Table 6: computational time, %1 iterations\n\n"
                       "N independent CPG + learner instances, the batch engine on one thread (as "
                       "`gaitlab-cli "
                       "bench --cpgs N --iterations %1`), best of three for N ≤ 64; beside the "
                       "times of thesis "
                       "Table 6 (Python, mean of ten runs). The thesis did not run N = 1024.\n\n"
                       "| N | PLM s | PLM ns/step | thesis PLM s | speed-up | SNM s | SNM ns/step "
                       "| thesis SNM s "
                       "| speed-up |\n|---|---|---|---|---|---|---|---|---|\n")
            .arg(iterations);
    for (const Row &row : rows) {
        const QString plmRatio = ratio(row.thesisPlm, row.plmSeconds);
        const QString snmRatio = ratio(row.thesisSnm, row.snmSeconds);
        text +=
            QStringLiteral("| %1 | %2 | %3 | %4 | %5 | %6 | %7 | %8 | %9 |\n")
                .arg(row.instances)
                .arg(seconds(row.plmSeconds), nsPerStep(row.plmSeconds, row.instances, iterations),
                     row.thesisPlm < 0 ? QStringLiteral("—") : seconds(row.thesisPlm),
                     plmRatio.isEmpty() ? QStringLiteral("—") : plmRatio + QStringLiteral("×"),
                     seconds(row.snmSeconds), nsPerStep(row.snmSeconds, row.instances, iterations),
                     row.thesisSnm < 0 ? QStringLiteral("—") : seconds(row.thesisSnm),
                     snmRatio.isEmpty() ? QStringLiteral("—") : snmRatio + QStringLiteral("×"));
    }
    if (!rows.empty()) {
        const Row &last = rows.back();
        text +=
            QStringLiteral("\nThe thesis's PLM times barely grow with N (fixed Python overhead); "
                           "its SNM times grow linearly. Here both grow linearly from N ≈ 32; "
                           "SNM costs %1× PLM per instance-step at N = %2.\n")
                .arg(last.snmSeconds / last.plmSeconds, 0, 'f', 2)
                .arg(last.instances);
    }
    return text;
}
