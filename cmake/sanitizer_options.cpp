// Default options of the sanitized build (-DKAPPACVT_SANITIZE=ON, DESIGN §17), linked into
// every executable so that ctest, the CLI tests and a developer's shell all get them:
// - allocator_may_return_null=1: an allocation that cannot be served returns null (throws
//   std::bad_alloc from new) as it does without ASan, instead of aborting; the readers must
//   handle that like any out-of-memory;
// - detect_odr_violation=0: VTK and ParaView are not instrumented and some of their globals
//   are defined in several of their shared libraries (false positives);
// - detect_leaks=0: VTK and ParaView keep singletons alive until exit (not our leaks; a
//   leak check would make every kcvt run fail);
// - UBSan prints a stack trace; -fno-sanitize-recover=undefined makes any finding fatal.
extern "C" const char* __asan_default_options()
{
  return "allocator_may_return_null=1:detect_odr_violation=0:detect_leaks=0";
}
extern "C" const char* __ubsan_default_options()
{
  return "print_stacktrace=1:halt_on_error=1";
}
