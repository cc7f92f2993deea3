// Linked into every executable of the sanitizer build (scripts/test --sanitize) and nowhere else.
//
// Qt unloads its plugins (the xcb platform plugin, image formats) and Mesa its driver with dlclose
// before LeakSanitizer scans memory at exit. Memory those libraries still reach from their own
// globals is then reported as leaked "from <unknown module>": the globals are unmapped, so LSan
// sees no pointer to it, and the unmapped code has no name for a suppression to match. Keeping
// every library mapped until exit makes that memory reachable again, as it really is, and any
// report left names its module. Nothing is leaked by this: the process is about to end.
//
// The executable's own definition comes first in symbol lookup, ahead of libc (and libasan), for
// every library, including the ones dlopen loads later; -Wl,--export-dynamic-symbol=dlclose puts
// it in the dynamic symbol table (see stringsculpt_sanitizer_runtime in CMakeLists.txt).
extern "C" int dlclose(void* handle);

extern "C" int dlclose(void* handle) {
    (void)handle;
    return 0; // success, as dlclose reports it
}
