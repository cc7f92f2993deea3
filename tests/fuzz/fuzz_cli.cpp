// fuzz_cli and fuzz_cli_run: the command-line parser of every stringsculpt-cli subcommand of the
// CLI (app/cli: info, validate, check, suggest, formfind, tensegrity, pattern, export, import,
// meshinfo, natnet-sim, natnet-listen, and the option tables of render and buildsheet, which need
// VTK to run and are parsed only: ViewsCommandSpecs.h). Byte 0 picks the command, the rest is its
// arguments, split at NUL bytes; both targets share the seed corpus tests/fuzz/corpus/fuzz_cli.
//
// fuzz_cli (this file as it is, in scripts/fuzz's list): each command line is parsed against the
// command's option table (parseArguments, what the dispatcher does) and every value is read through
// Invocation as the commands' run() read them — text, number, integer, length with its unit.
//
// fuzz_cli_run (this file with STRINGSCULPT_FUZZ_CLI_RUN; `TARGETS=fuzz_cli_run scripts/fuzz`):
// the same, then the command is run through runCommand — its own checks of its values, and the
// work they allow (a form-finding, a tensegrity solve, an export) — in an empty scratch folder that
// is the working directory: an argument with a '/' is refused before anything runs, so every file a
// command reads is missing and every file it writes (a tensegrity --out, a pattern --save-as) lands
// in the scratch folder, which is emptied after each input. It runs at a few hundred inputs a
// second (the solvers' time, not the parser's), so it is kept out of the 10^6-execution list.
// natnet-sim and natnet-listen (they open sockets and run for seconds), render and buildsheet
// (VTK) are parsed only in both.
//
// Beyond "no crash, no UB, no leak": a refused command line has a one-line reason and is refused
// again the same way; a run's exit status is 0, 1 or 2, and 2 comes with a message on stderr.
#include "CheckCli.h"
#include "Command.h"
#include "ImportCli.h"
#include "InputCli.h"
#include "InterchangeCli.h"
#include "ModelCli.h"
#include "PatternCli.h"
#include "SuggestCli.h"
#include "TensegrityCli.h"
#include "ViewsCommandSpecs.h"

#include <QCoreApplication>
#include <QDir>
#include <QTemporaryDir>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

namespace {

using namespace app::cli;

[[noreturn]] void fail(const char* what, const QString& detail = {}) {
    std::fprintf(stderr, "fuzz_cli: %s %s\n", what, qPrintable(detail));
    std::abort();
}

struct Commands {
    InfoCommand info;
    ValidateCommand validate;
    CheckCommand check;
    SuggestCommand suggest;
    FormFindCommand formfind;
    TensegrityCommand tensegrity;
    PatternCommand pattern;
    ExportCommand exportCommand;
    ImportCommand import;
    MeshInfoCommand meshinfo;
    NatnetSimCommand natnetSim;
    NatnetListenCommand natnetListen;
    std::vector<const Command*> runnable{&info,     &validate,   &check,   &suggest,
                                         &formfind, &tensegrity, &pattern, &exportCommand,
                                         &import,   &meshinfo};
    std::vector<const CommandSpec*> parseOnly{&natnetSim.spec(), &natnetListen.spec(),
                                              &renderCommandSpec(), &buildSheetCommandSpec()};
};

Commands* commands = nullptr;
QTemporaryDir* scratch = nullptr;

#ifdef STRINGSCULPT_FUZZ_CLI_RUN
void emptyScratch() {
    QDir dir(scratch->path());
    for (const QFileInfo& entry :
         dir.entryInfoList(QDir::NoDotAndDotDot | QDir::AllEntries | QDir::Hidden | QDir::System)) {
        if (entry.isDir() && !entry.isSymLink())
            QDir(entry.filePath()).removeRecursively();
        else
            QFile::remove(entry.filePath());
    }
}
#endif

/// Reads every option as the commands' run() do: as text, as a number, as an integer, as a length.
void readValues(const CommandSpec& spec, const ParsedArguments& parsed) {
    QString outText;
    QString errText;
    QTextStream out(&outText);
    QTextStream err(&errText);
    const Invocation in(spec, parsed, out, err);
    for (const Option& o : spec.options) {
        if (in.isSet(o.name()) !=
            (parsed.flags.contains(o.name()) || parsed.values.contains(o.name())))
            fail("isSet disagrees with the parse for", o.name());
        if (o.valueName.isEmpty())
            continue;
        (void)in.value(o.name());
        double number = 0;
        int integer = 0;
        const bool isNumber = in.number(o.name(), -1e6, 1e6, &number);
        (void)in.integer(o.name(), 0, 65535, &integer);
        (void)in.quantity(o.name(), 0.001, 1e5, QStringLiteral("a length in mm"), &number);
        if (!isNumber && errText.isEmpty())
            fail("a refused number must say why:", o.name());
    }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
    scratch = new QTemporaryDir;
    if (!scratch->isValid())
        fail("no scratch folder");
    // Settings and the pattern library (QStandardPaths) stay in the scratch folder, too.
    qputenv("XDG_DATA_HOME", QFile::encodeName(scratch->path() + "/data"));
    qputenv("XDG_CONFIG_HOME", QFile::encodeName(scratch->path() + "/config"));
    static QCoreApplication application(*argc, *argv);
    QDir::setCurrent(scratch->path());
    commands = new Commands;
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0 || size > 4096)
        return 0;
    const std::size_t total = commands->runnable.size() + commands->parseOnly.size();
    const std::size_t pick = data[0] % total;
    const bool run = pick < commands->runnable.size();
    const CommandSpec& spec = run ? commands->runnable[pick]->spec()
                                  : *commands->parseOnly[pick - commands->runnable.size()];
    QStringList args;
    if (size > 1)
        for (const QByteArray& part :
             QByteArray(reinterpret_cast<const char*>(data + 1), qsizetype(size - 1)).split('\0'))
            args << QString::fromUtf8(part);
    for (const QString& arg : args)
        if (arg.contains(QLatin1Char('/')) || arg.contains(QLatin1Char('\\')))
            return 0; // every path stays inside the scratch folder

    ParsedArguments parsed;
    QString why;
    const bool ok = parseArguments(spec, args, &parsed, &why);
    ParsedArguments again;
    QString whyAgain;
    if (parseArguments(spec, args, &again, &whyAgain) != ok || why != whyAgain)
        fail("the same command line parsed differently twice:", why + " / " + whyAgain);
    if (!ok) {
        if (why.isEmpty() || why.contains(QLatin1Char('\n')))
            fail("a refused command line needs a one-line reason:", why);
    } else {
        for (auto it = parsed.values.cbegin(); it != parsed.values.cend(); ++it) {
            const Option* o = spec.option(it.key());
            if (!o || o->valueName.isEmpty())
                fail("a value for an option that takes none:", it.key());
        }
        for (const QString& flag : parsed.flags) {
            const Option* o = spec.option(flag);
            if (!o || !o->valueName.isEmpty())
                fail("a flag that is not one:", flag);
        }
        if (spec.positional.name.isEmpty() && !parsed.positional.isEmpty())
            fail("a positional argument for a command without one");
        if (!parsed.help)
            readValues(spec, parsed);
    }
#ifndef STRINGSCULPT_FUZZ_CLI_RUN
    (void)run;
    return 0;
#else
    if (!run)
        return 0;

    QString outText;
    QString errText;
    QTextStream out(&outText);
    QTextStream err(&errText);
    const int code = runCommand(*commands->runnable[pick], args, out, err);
    out.flush();
    err.flush();
    if (code < 0 || code > 2)
        fail("exit status out of 0..2:", QString::number(code));
    if (code == 2 && errText.trimmed().isEmpty())
        fail("usage or bad input without a message on stderr");
    if (!ok && code != 2)
        fail("a command line the parser refused ran");
    emptyScratch();
    return 0;
#endif
}
