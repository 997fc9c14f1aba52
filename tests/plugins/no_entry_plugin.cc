// A shared library without the entry point: wiper must refuse it.
extern "C" int some_other_function(void) { return 42; }
