# libFuzzer targets (clang): fuzz_<target>.c
