// fuzz_sculpt_file: model::SculptFile::read on arbitrary bytes. Beyond "no crash, no UB, no leak":
// a document that reads back must write, and what it writes must read again to the same bytes
// (the writer is deterministic; docs/FILE_FORMAT.md).
#include "model/SculptFile.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const QByteArray bytes =
        QByteArray::fromRawData(reinterpret_cast<const char*>(data), qsizetype(size));
    const model::SculptFile::ReadResult r = model::SculptFile::read(bytes);
    if (!r.ok) {
        if (r.errors.isEmpty()) {
            std::fprintf(stderr, "read failed without a reason\n");
            std::abort();
        }
        if (r.errors.size() > model::SculptFile::maxErrors + 1) {
            std::fprintf(stderr, "%d errors, more than maxErrors\n", int(r.errors.size()));
            std::abort();
        }
        return 0;
    }
    const QByteArray written = model::SculptFile::write(r.data);
    const model::SculptFile::ReadResult again = model::SculptFile::read(written);
    if (!again.ok) {
        std::fprintf(stderr, "a document that was read does not read back after writing: %s\n",
                     qPrintable(again.errors.join(QStringLiteral("; "))));
        std::abort();
    }
    if (model::SculptFile::write(again.data) != written) {
        std::fprintf(stderr, "write(read(write(x))) != write(x)\n");
        std::abort();
    }
    return 0;
}
