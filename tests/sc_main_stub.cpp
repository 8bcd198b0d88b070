// libsystemc defines main() and needs an sc_main; the tests use GoogleTest's main
// instead, which wins at link time, so this one is never called.
extern "C" int sc_main(int, char**) { return 0; }
