// Included first in every translation unit built by GCC 12 for x86 (CMakeLists.txt).
//
// GCC 12's own AVX-512 intrinsics leave their "undefined" vectors uninitialised on purpose
// (`__m512d __Y = __Y;` in avx512fintrin.h), and its -Wmaybe-uninitialized and
// -Wuninitialized report that line wherever Eigen inlines such an intrinsic: about 9,500
// warnings in one build, every one located in GCC's header, which buried the project's own.
// Including the intrinsics once, here, under a pragma silences exactly the warnings located
// in those headers; every other location keeps the warnings of -Wall -Wextra.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
