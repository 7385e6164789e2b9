// main() for a fuzz target built without libFuzzer: feeds every file named on the command
// line (or found in a named folder) to LLVMFuzzerTestOneInput once. A target reports a
// violated property by aborting, which fails the test.

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cstdint>
#include <cstdio>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QStringList files;
    for (const QString &argument : app.arguments().mid(1)) {
        const QFileInfo info(argument);
        if (info.isDir()) {
            for (const QString &name : QDir(argument).entryList(QDir::Files, QDir::Name))
                files << QDir(argument).filePath(name);
        } else {
            files << argument;
        }
    }
    if (files.isEmpty()) {
        std::fprintf(stderr, "usage: %s FILE|FOLDER...\n", argv[0]);
        return 2;
    }
    for (const QString &path : files) {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly)) {
            std::fprintf(stderr, "cannot read %s\n", qPrintable(path));
            return 1;
        }
        const QByteArray data = file.readAll();
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(data.constData()),
                               std::size_t(data.size()));
    }
    std::printf("%lld inputs replayed\n", static_cast<long long>(files.size()));
    return 0;
}
