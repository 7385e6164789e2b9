#pragma once

#include <QString>

#include <vector>

// The help text of gaitlab-cli: one table of commands and their options, each with its range
// and default. --help prints it; the man page gaitlab-cli(1) and the bash completion are made
// at build time from that printed text, so the three cannot drift apart.

struct CliOptionHelp
{
    const char *names; // "--method", "-h, --help"
    const char *value; // "plm|snm", "N", "FILE.csv"; empty for a flag
    QString text;      // what it does, its range and its default
};

struct CliCommandHelp
{
    const char *name;
    const char *summary; // one line for the command list
    const char *description;
    std::vector<CliOptionHelp> options;
    bool listsHyperparameters = false; // takes --set KEY=VALUE
};

const std::vector<CliCommandHelp> &cliCommandTable();
const CliCommandHelp *findCliCommand(const QString &name);

// "gaitlab-cli COMMAND [options]", the commands, the global options and the exit status.
QString cliUsageText();
// One command's usage, its options with ranges and defaults, and (learn, walk, bench, sweep)
// every --set key with its range and default. Empty for an unknown command.
QString cliCommandHelpText(const QString &command);
// "gaitlab-cli 0.1.0".
QString cliVersionText();
