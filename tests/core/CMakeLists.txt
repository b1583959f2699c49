# engine/core (tests/core, names Core*): error lines made printable, UTF-8 checked against glibc's
# iconv decoder.
specula_test(test_core SOURCES printable_line_test.cpp DEPS specula_core)
