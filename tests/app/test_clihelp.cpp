#include <gtest/gtest.h>

#include <QRegularExpression>

#include "cliarguments.h"
#include "clihelp.h"
#include "settings.h"

namespace {

CliParseResult parse(const QString &line)
{
    return parseCliArguments(line.split(' ', Qt::SkipEmptyParts));
}

std::string text(const QString &value)
{
    return value.toStdString();
}

} // namespace

TEST(CliHelp, VersionIsTheProjectVersion)
{
    for (const char *line : {"--version", "-V"}) {
        const CliParseResult r = parse(line);
        EXPECT_FALSE(r.arguments.has_value());
        EXPECT_TRUE(r.error.isEmpty());
        EXPECT_EQ(text(r.helpText), "gaitlab-cli " GAITLAB_VERSION "\n") << line;
    }
}

TEST(CliHelp, GeneralHelpListsEveryCommand)
{
    const QString help = parse("--help").helpText;
    EXPECT_TRUE(help.startsWith("usage: gaitlab-cli COMMAND [options]")) << text(help);
    for (const CliCommandHelp &command : cliCommandTable())
        EXPECT_TRUE(help.contains(QStringLiteral("\n  %1 ").arg(command.name))) << command.name;
    EXPECT_TRUE(help.contains("Exit status:"));
    EXPECT_EQ(parse("help").helpText, help);
    EXPECT_EQ(parse("-h").helpText, help);
}

// gaitlab-cli COMMAND --help (and help COMMAND) prints that command's own options, each with
// its range and default, not the general usage.
TEST(CliHelp, CommandHelpListsItsOwnOptionsWithRangesAndDefaults)
{
    for (const CliCommandHelp &command : cliCommandTable()) {
        const QString name = QString::fromUtf8(command.name);
        const QString help = parse(name + " --help").helpText;
        ASSERT_FALSE(help.isEmpty()) << command.name;
        EXPECT_EQ(parse("help " + name).helpText, help);
        EXPECT_EQ(parse(name + " -h").helpText, help);
        EXPECT_TRUE(help.startsWith("usage: gaitlab-cli " + name + " ")) << text(help);
        EXPECT_FALSE(help.contains("COMMAND")) << command.name;
        for (const CliOptionHelp &option : command.options)
            EXPECT_TRUE(help.contains(QStringLiteral("\n  %1").arg(option.names)))
                << command.name << " " << option.names;
        // Every --set key with its range and default.
        const gaitlab::Settings defaults;
        for (const gaitlab::ParameterInfo &info : gaitlab::parameterTable()) {
            const QString row =
                QStringLiteral("\n  %1 ").arg(info.key) + QString(14 - qstrlen(info.key), ' ') +
                QString::fromStdString(gaitlab::formatRange(info)) +
                QStringLiteral(", default %1:").arg(defaults.*(info.field), 0, 'g', 6);
            EXPECT_TRUE(help.contains(row)) << command.name << " lacks " << text(row);
        }
    }
    const QString learn = parse("learn --help").helpText;
    EXPECT_TRUE(learn.contains("--iterations N")) << text(learn);
    EXPECT_TRUE(learn.contains("[0, 1e10]. Default: 20000.")) << text(learn);
    EXPECT_TRUE(learn.contains("--dphi VALUE")) << text(learn);
    EXPECT_FALSE(learn.contains("--cpgs")) << "bench's option in learn's help";
    const QString walk = parse("walk --help").helpText;
    EXPECT_TRUE(walk.contains("[0.005, 0.1]. Default: 0.05.")) << text(walk);
    EXPECT_TRUE(walk.contains("Default: 30.")) << text(walk);
    EXPECT_TRUE(parse("bench --help").helpText.contains("[1, 1000000]. Default: 64."));
    EXPECT_TRUE(parse("sweep --help").helpText.contains("--dphi FROM:TO:STEP"));
}

// Every line of every help text fits 100 columns (man pages and terminals).
TEST(CliHelp, LinesFitOneHundredColumns)
{
    QStringList texts{cliUsageText()};
    for (const CliCommandHelp &command : cliCommandTable())
        texts << cliCommandHelpText(command.name);
    for (const QString &help : texts)
        for (const QString &line : help.split('\n'))
            EXPECT_LE(line.size(), 100) << text(line);
}

// What the help documents, the parser accepts: every documented option is known to it (a
// bad value is refused naming the option, never as an unknown option).
TEST(CliHelp, EveryDocumentedOptionIsParsed)
{
    for (const CliCommandHelp &command : cliCommandTable())
        for (const CliOptionHelp &option : command.options) {
            const QString names = QString::fromUtf8(option.names);
            if (names.contains("--help"))
                continue;
            const QString line = QStringLiteral("%1 %2%3").arg(
                command.name, names, *option.value ? QStringLiteral(" bogus") : QString());
            const CliParseResult r = parse(line);
            EXPECT_FALSE(r.error.contains("nknown option")) << text(line) << ": " << text(r.error);
            if (!*option.value)
                EXPECT_TRUE(r.arguments.has_value()) << text(line) << ": " << text(r.error);
        }
}

TEST(CliHelp, UnknownCommandHasNoHelp)
{
    EXPECT_TRUE(cliCommandHelpText("fly").isEmpty());
    EXPECT_EQ(findCliCommand("fly"), nullptr);
    EXPECT_EQ(parse("help fly").helpText, cliUsageText());
}
