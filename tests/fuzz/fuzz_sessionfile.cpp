// Fuzz target for SessionFile::fromJson, the parser of every session, preset and autosave
// file. Beyond "no crash, no sanitizer report": a refusal always has a message, and whatever
// is accepted is valid, round-trips exactly and restores into a learner.

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "learner.h"
#include "sessionfile.h"

namespace {

[[noreturn]] void violated(const char *property, const QByteArray &detail)
{
    std::fprintf(stderr, "fuzz_sessionfile: %s\n%s\n", property, detail.constData());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArray input =
        QByteArray::fromRawData(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    QString error;
    const auto session = SessionFile::fromJson(input, &error);
    if (!session) {
        if (error.isEmpty())
            violated("refused without a message", input);
        return 0;
    }
    if (gaitlab::validate(session->settings) || gaitlab::validateDphi(session->dphi))
        violated("accepted settings or dphi that validation refuses", input);

    const QByteArray json = SessionFile::toJson(*session);
    const auto again = SessionFile::fromJson(json, &error);
    if (!again)
        violated("what was accepted does not read back", error.toUtf8() + "\n" + json);
    if (SessionFile::toJson(*again) != json)
        violated("the round trip is not exact", json);

    if (session->state) {
        gaitlab::Learner learner(session->method, session->settings, session->dphi, session->seed);
        if (const auto why = learner.restore(*session->state))
            violated("an accepted state does not restore", QByteArray::fromStdString(*why));
        // A few steps from an arbitrary finite state: UBSan and ASan watch the learner.
        learner.step(3);
    }
    return 0;
}
