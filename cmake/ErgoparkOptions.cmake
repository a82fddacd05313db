# Warnings and sanitizers live on an INTERFACE target that only ergopark's own targets link,
# so third-party headers and find_package targets are never built with -Werror.
add_library(ergopark_options INTERFACE)
# Our asserts guard invariants that fail only if the code is wrong: always on, in every build type
# (Eigen's own bounds checks stay off in optimised builds).
target_compile_options(ergopark_options INTERFACE -UNDEBUG $<$<NOT:$<CONFIG:Debug>>:-DEIGEN_NO_DEBUG>)
# Shared libraries: let calls within a library inline and bind locally (no interposition via the PLT).
target_compile_options(ergopark_options INTERFACE -fno-semantic-interposition)
# Functions start on a cache line, so that where the linker places one (which changes with any edit
# elsewhere in the library) does not move its loops across the front end's 64-byte windows: unaligned,
# the same sampling code ran 2.5 % slower after libergopark was relinked from the same objects.
target_compile_options(ergopark_options INTERFACE -falign-functions=64)
target_compile_options(ergopark_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wdouble-promotion
  $<$<BOOL:${ERGOPARK_WARNINGS_AS_ERRORS}>:-Werror>
  # GCC 12 reports false maybe-uninitialized warnings inside its own AVX-512 intrinsics when Eigen's
  # packet code is inlined into ours; they are not about our code.
  $<$<BOOL:${ERGOPARK_NATIVE}>:-march=native -Wno-maybe-uninitialized>)
if(ERGOPARK_SANITIZE OR ERGOPARK_FUZZ)
  target_compile_options(ergopark_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(ergopark_options INTERFACE -fsanitize=address,undefined)
endif()
