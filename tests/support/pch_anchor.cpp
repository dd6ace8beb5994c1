// Compiles the test suites' precompiled header once; nothing else.
