# Every tracked C++ file is clang-formatted (the project's style rule, checked like any test).
add_test(NAME Format.ClangFormat COMMAND ${PROJECT_SOURCE_DIR}/tools/check-format.sh)
