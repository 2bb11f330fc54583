// @file cxx_names.cpp: names that generated code cannot give to a user's model, by what they
// would clash with. The macro and global-name lists were read off the C and C++ headers that
// generated headers and typical controllers include (<cmath> <cstddef> <limits> <array> <cstdio>
// <cstdlib> <cerrno> <cstdint> <climits> <cfloat> <cassert> <cstring>), in c++17 and gnu++17,
// with g++ 12 on x86-64 (glibc) and arm-none-eabi-g++ 12 (newlib), by
// scripts/list_c_names.py; tests/generator/model/test_names.cpp checks the macros against the
// compilers installed where the tests run.
#include "impactgen/support/cxx_names.hpp"

#include <algorithm>
#include <set>
#include <sstream>

namespace impactgen {
namespace {

// splits a space-separated list into a set
std::set<std::string, std::less<>> word_set(const char* words) {
  std::set<std::string, std::less<>> out;
  std::istringstream in(words);
  for (std::string w; in >> w;) out.insert(w);
  return out;
}

// clang-format off
constexpr const char* kKeywords =
    "alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t "
    "char16_t char32_t class compl concept const consteval constexpr constinit const_cast "
    "continue co_await co_return co_yield decltype default delete do double dynamic_cast else "
    "enum explicit export extern false float for friend goto if inline int long mutable "
    "namespace new noexcept not not_eq nullptr operator or or_eq private protected public "
    "register reinterpret_cast requires return short signed sizeof static static_assert "
    "static_cast struct switch template this thread_local throw true try typedef typeid "
    "typename union unsigned using virtual void volatile wchar_t while xor xor_eq final "
    "override import module";

// object-like macros (function-like ones only expand before '(', which never follows a name)
constexpr const char* kMacros =
    "AIO_PRIO_DELTA_MAX BC_BASE_MAX BC_DIM_MAX BC_SCALE_MAX BC_STRING_MAX BIG_ENDIAN BOOL_MAX "
    "BOOL_WIDTH BUFSIZ BYTE_ORDER CHARCLASS_NAME_MAX CHAR_BIT CHAR_MAX CHAR_MIN CHAR_WIDTH "
    "COLL_WEIGHTS_MAX DBL_DECIMAL_DIG DBL_DIG DBL_EPSILON DBL_HAS_SUBNORM DBL_MANT_DIG DBL_MAX "
    "DBL_MAX_10_EXP DBL_MAX_EXP DBL_MIN DBL_MIN_10_EXP DBL_MIN_EXP DBL_TRUE_MIN DECIMAL_DIG "
    "DELAYTIMER_MAX E2BIG EACCES EADDRINUSE EADDRNOTAVAIL EADV EAFNOSUPPORT EAGAIN EALREADY EBADE "
    "EBADF EBADFD EBADMSG EBADR EBADRQC EBADSLT EBFONT EBUSY ECANCELED ECHILD ECHRNG ECOMM "
    "ECONNABORTED ECONNREFUSED ECONNRESET EDEADLK EDEADLOCK EDESTADDRREQ EDOM EDOTDOT EDQUOT "
    "EEXIST EFAULT EFBIG EFTYPE EHOSTDOWN EHOSTUNREACH EHWPOISON EIDRM EILSEQ EINPROGRESS EINTR "
    "EINVAL EIO EISCONN EISDIR EISNAM EKEYEXPIRED EKEYREJECTED EKEYREVOKED EL2HLT EL2NSYNC EL3HLT "
    "EL3RST ELIBACC ELIBBAD ELIBEXEC ELIBMAX ELIBSCN ELNRNG ELOOP EMEDIUMTYPE EMFILE EMLINK "
    "EMSGSIZE EMULTIHOP ENAMETOOLONG ENAVAIL ENETDOWN ENETRESET ENETUNREACH ENFILE ENOANO ENOBUFS "
    "ENOCSI ENODATA ENODEV ENOENT ENOEXEC ENOKEY ENOLCK ENOLINK ENOMEDIUM ENOMEM ENOMSG ENONET "
    "ENOPKG ENOPROTOOPT ENOSPC ENOSR ENOSTR ENOSYS ENOTBLK ENOTCONN ENOTDIR ENOTEMPTY ENOTNAM "
    "ENOTRECOVERABLE ENOTSOCK ENOTSUP ENOTTY ENOTUNIQ ENXIO EOF EOPNOTSUPP EOVERFLOW EOWNERDEAD "
    "EPERM EPFNOSUPPORT EPIPE EPROTO EPROTONOSUPPORT EPROTOTYPE ERANGE EREMCHG EREMOTE EREMOTEIO "
    "ERESTART ERFKILL EROFS ESHUTDOWN ESOCKTNOSUPPORT ESPIPE ESRCH ESRMNT ESTALE ESTRPIPE ETIME "
    "ETIMEDOUT ETOOMANYREFS ETXTBSY EUCLEAN EUNATCH EUSERS EWOULDBLOCK EXDEV EXFULL EXIT_FAILURE "
    "EXIT_SUCCESS EXPR_NEST_MAX FD_SETSIZE FILENAME_MAX FLT_DECIMAL_DIG FLT_DIG FLT_EPSILON "
    "FLT_EVAL_METHOD FLT_HAS_SUBNORM FLT_MANT_DIG FLT_MAX FLT_MAX_10_EXP FLT_MAX_EXP FLT_MIN "
    "FLT_MIN_10_EXP FLT_MIN_EXP FLT_RADIX FLT_ROUNDS FLT_TRUE_MIN FOPEN_MAX FP_ILOGB0 FP_ILOGBNAN "
    "FP_INFINITE FP_INT_DOWNWARD FP_INT_TONEAREST FP_INT_TONEARESTFROMZERO FP_INT_TOWARDZERO "
    "FP_INT_UPWARD FP_LLOGB0 FP_LLOGBNAN FP_NAN FP_NORMAL FP_SUBNORMAL FP_ZERO "
    "HAVE_INITFINI_ARRAY HOST_NAME_MAX HUGE_VAL HUGE_VALF HUGE_VALL HUGE_VAL_F128 HUGE_VAL_F32 "
    "HUGE_VAL_F32X HUGE_VAL_F64 HUGE_VAL_F64X INFINITY INT16_MAX INT16_MIN INT16_WIDTH INT32_MAX "
    "INT32_MIN INT32_WIDTH INT64_MAX INT64_MIN INT64_WIDTH INT8_MAX INT8_MIN INT8_WIDTH "
    "INTMAX_MAX INTMAX_MIN INTMAX_WIDTH INTPTR_MAX INTPTR_MIN INTPTR_WIDTH INT_FAST16_MAX "
    "INT_FAST16_MIN INT_FAST16_WIDTH INT_FAST32_MAX INT_FAST32_MIN INT_FAST32_WIDTH "
    "INT_FAST64_MAX INT_FAST64_MIN INT_FAST64_WIDTH INT_FAST8_MAX INT_FAST8_MIN INT_FAST8_WIDTH "
    "INT_LEAST16_MAX INT_LEAST16_MIN INT_LEAST16_WIDTH INT_LEAST32_MAX INT_LEAST32_MIN "
    "INT_LEAST32_WIDTH INT_LEAST64_MAX INT_LEAST64_MIN INT_LEAST64_WIDTH INT_LEAST8_MAX "
    "INT_LEAST8_MIN INT_LEAST8_WIDTH INT_MAX INT_MIN INT_WIDTH IOV_MAX LDBL_DECIMAL_DIG LDBL_DIG "
    "LDBL_EPSILON LDBL_HAS_SUBNORM LDBL_MANT_DIG LDBL_MAX LDBL_MAX_10_EXP LDBL_MAX_EXP LDBL_MIN "
    "LDBL_MIN_10_EXP LDBL_MIN_EXP LDBL_TRUE_MIN LINE_MAX LITTLE_ENDIAN LLONG_MAX LLONG_MIN "
    "LLONG_WIDTH LOGIN_NAME_MAX LONG_BIT LONG_LONG_MAX LONG_LONG_MIN LONG_MAX LONG_MIN LONG_WIDTH "
    "L_ctermid L_cuserid L_tmpnam MATH_ERREXCEPT MATH_ERRNO MAXFLOAT MAX_CANON MAX_INPUT "
    "MB_CUR_MAX MB_LEN_MAX MQ_PRIO_MAX M_1_PI M_1_PIf M_1_PIf128 M_1_PIf32 M_1_PIf32x M_1_PIf64 "
    "M_1_PIf64x M_1_PIl M_2_PI M_2_PIf M_2_PIf128 M_2_PIf32 M_2_PIf32x M_2_PIf64 M_2_PIf64x "
    "M_2_PIl M_2_SQRTPI M_2_SQRTPIf M_2_SQRTPIf128 M_2_SQRTPIf32 M_2_SQRTPIf32x M_2_SQRTPIf64 "
    "M_2_SQRTPIf64x M_2_SQRTPIl M_3PI_4 M_E M_Ef M_Ef128 M_Ef32 M_Ef32x M_Ef64 M_Ef64x M_El "
    "M_INVLN2 M_IVLN10 M_LN10 M_LN10f M_LN10f128 M_LN10f32 M_LN10f32x M_LN10f64 M_LN10f64x "
    "M_LN10l M_LN2 M_LN2HI M_LN2LO M_LN2f M_LN2f128 M_LN2f32 M_LN2f32x M_LN2f64 M_LN2f64x M_LN2l "
    "M_LOG10E M_LOG10Ef M_LOG10Ef128 M_LOG10Ef32 M_LOG10Ef32x M_LOG10Ef64 M_LOG10Ef64x M_LOG10El "
    "M_LOG2E M_LOG2Ef M_LOG2Ef128 M_LOG2Ef32 M_LOG2Ef32x M_LOG2Ef64 M_LOG2Ef64x M_LOG2El M_LOG2_E "
    "M_PI M_PI_2 M_PI_2f M_PI_2f128 M_PI_2f32 M_PI_2f32x M_PI_2f64 M_PI_2f64x M_PI_2l M_PI_4 "
    "M_PI_4f M_PI_4f128 M_PI_4f32 M_PI_4f32x M_PI_4f64 M_PI_4f64x M_PI_4l M_PIf M_PIf128 M_PIf32 "
    "M_PIf32x M_PIf64 M_PIf64x M_PIl M_SQRT1_2 M_SQRT1_2f M_SQRT1_2f128 M_SQRT1_2f32 "
    "M_SQRT1_2f32x M_SQRT1_2f64 M_SQRT1_2f64x M_SQRT1_2l M_SQRT2 M_SQRT2f M_SQRT2f128 M_SQRT2f32 "
    "M_SQRT2f32x M_SQRT2f64 M_SQRT2f64x M_SQRT2l M_SQRT3 M_SQRTPI M_TWOPI NAME_MAX NAN NFDBITS "
    "NGROUPS_MAX NL_ARGMAX NL_LANGMAX NL_MSGMAX NL_NMAX NL_SETMAX NL_TEXTMAX NULL NZERO PATH_MAX "
    "PDP_ENDIAN PIPE_BUF PTHREAD_CREATE_DETACHED PTHREAD_CREATE_JOINABLE "
    "PTHREAD_DESTRUCTOR_ITERATIONS PTHREAD_EXPLICIT_SCHED PTHREAD_INHERIT_SCHED PTHREAD_KEYS_MAX "
    "PTHREAD_SCOPE_PROCESS PTHREAD_SCOPE_SYSTEM PTHREAD_STACK_MIN PTRDIFF_MAX PTRDIFF_MIN "
    "PTRDIFF_WIDTH P_tmpdir RAND_MAX RENAME_EXCHANGE RENAME_NOREPLACE RENAME_WHITEOUT RE_DUP_MAX "
    "RTSIG_MAX SCHAR_MAX SCHAR_MIN SCHAR_WIDTH SCHED_FIFO SCHED_OTHER SCHED_RR SEEK_CUR SEEK_DATA "
    "SEEK_END SEEK_HOLE SEEK_SET SEM_VALUE_MAX SHRT_MAX SHRT_MIN SHRT_WIDTH SIG_ATOMIC_MAX "
    "SIG_ATOMIC_MIN SIG_ATOMIC_WIDTH SIZE_MAX SIZE_WIDTH SNAN SNANF SNANF128 SNANF32 SNANF32X "
    "SNANF64 SNANF64X SNANL SSIZE_MAX TMP_MAX TTY_NAME_MAX UCHAR_MAX UCHAR_WIDTH UINT16_MAX "
    "UINT16_WIDTH UINT32_MAX UINT32_WIDTH UINT64_MAX UINT64_WIDTH UINT8_MAX UINT8_WIDTH "
    "UINTMAX_MAX UINTMAX_WIDTH UINTPTR_MAX UINTPTR_WIDTH UINT_FAST16_MAX UINT_FAST16_WIDTH "
    "UINT_FAST32_MAX UINT_FAST32_WIDTH UINT_FAST64_MAX UINT_FAST64_WIDTH UINT_FAST8_MAX "
    "UINT_FAST8_WIDTH UINT_LEAST16_MAX UINT_LEAST16_WIDTH UINT_LEAST32_MAX UINT_LEAST32_WIDTH "
    "UINT_LEAST64_MAX UINT_LEAST64_WIDTH UINT_LEAST8_MAX UINT_LEAST8_WIDTH UINT_MAX UINT_WIDTH "
    "ULLONG_MAX ULLONG_WIDTH ULONG_LONG_MAX ULONG_MAX ULONG_WIDTH USHRT_MAX USHRT_WIDTH WCHAR_MAX "
    "WCHAR_MIN WCHAR_WIDTH WCONTINUED WEXITED WINT_MAX WINT_MIN WINT_WIDTH WNOHANG WNOWAIT "
    "WORD_BIT WSTOPPED WUNTRACED XATTR_LIST_MAX XATTR_NAME_MAX XATTR_SIZE_MAX errno fd_set linux "
    "math_errhandling physadr quad signgam stderr stdin stdout strtodf unix ";

// names declared at global scope: a model's namespace cannot take them
constexpr const char* kGlobalNames =
    "FILE a64l abort abs acos acosf acosh acoshf acoshl acosl aligned_alloc arc4random "
    "arc4random_buf arc4random_uniform asin asinf asinh asinhf asinhl asinl asiprintf asniprintf "
    "asnprintf asprintf at_quick_exit atan atan2 atan2f atan2l atanf atanh atanhf atanhl atanl "
    "atexit atof atoff atoi atol atoll bcmp bcopy blkcnt_t blksize_t bsearch bzero caddr_t calloc "
    "canonicalize canonicalize_file_name cbrt cbrtf cbrtl ceil ceilf ceill cfree clearenv "
    "clearerr clearerr_unlocked clock_t clockid_t comparison_fn_t cookie_close_function_t "
    "cookie_io_functions_t cookie_read_function_t cookie_seek_function_t cookie_write_function_t "
    "copysign copysignf copysignl cos cosf cosh coshf coshl cosl ctermid cuserid daddr_t dev_t "
    "diprintf div div_t double_t dprintf drand48 drand48_data drand48_r drem dremf ecvt ecvt_r "
    "erand48 erand48_r erf erfc erfcf erfcl erff erfl error_t exit exp exp10 exp2 exp2f exp2l "
    "expf expl explicit_bzero expm1 expm1f expm1l fabs fabsf fabsl fclose fcloseall fcvt fcvt_r "
    "fd_mask fdim fdimf fdiml fdopen feof feof_unlocked ferror ferror_unlocked fflush "
    "fflush_unlocked ffs ffsl ffsll fgetc fgetc_unlocked fgetpos fgetpos64 fgets fgets_unlocked "
    "fileno fileno_unlocked finite finitef finitel fiprintf fiscanf float_t flockfile floor "
    "floorf floorl fls flsl flsll fma fmaf fmal fmax fmaxf fmaximum fmaximum_mag fmaximum_mag_num "
    "fmaximum_num fmaxl fmaxmag fmemopen fmin fminf fminimum fminimum_mag fminimum_mag_num "
    "fminimum_num fminl fminmag fmod fmodf fmodl fopen fopen64 fopencookie fpos64_t fpos_t "
    "fprintf fpurge fputc fputc_unlocked fputs fputs_unlocked fread fread_unlocked free freopen "
    "freopen64 frexp frexpf frexpl fromfp fromfpx fsblkcnt_t fscanf fseek fseeko fseeko64 fsetpos "
    "fsetpos64 fsfilcnt_t ftell ftello ftello64 ftrylockfile funlockfile funopen fwrite "
    "fwrite_unlocked gamma gamma_r gammaf gammaf_r gcvt getc getc_unlocked getchar "
    "getchar_unlocked getdelim getenv getline getloadavg getpayload getpt gets getsubopt getw "
    "gid_t grantpt hypot hypotf hypotl id_t ilogb ilogbf ilogbl in_addr_t in_port_t index "
    "infinity infinityf initstate initstate_r ino_t int16_t int32_t int64_t int8_t int_fast16_t "
    "int_fast32_t int_fast64_t int_fast8_t int_least16_t int_least32_t int_least64_t int_least8_t "
    "intmax_t intptr_t iprintf iscanf isinff isnanf itimerspec itoa j0 j0f j1 j1f jn jnf jrand48 "
    "jrand48_r key_t l64a labs lcong48 lcong48_r ldexp ldexpf ldexpl ldiv ldiv_t lgamma lgamma_r "
    "lgammaf lgammaf_r lgammal llabs lldiv lldiv_t llogb llrint llrintf llrintl llround llroundf "
    "llroundl locale_t log log10 log10f log10l log1p log1pf log1pl log2 log2f log2l logb logbf "
    "logbl logf logl lrand48 lrand48_r lrint lrintf lrintl lround lroundf lroundl malloc "
    "max_align_t mblen mbstowcs mbtowc memccpy memchr memcmp memcpy memfrob memmem memmove "
    "mempcpy memset mkdtemp mkostemp mkostemp64 mkostemps mkostemps64 mkstemp mkstemp64 mkstemps "
    "mkstemps64 mktemp mode_t modf modff modfl mrand48 mrand48_r nan nanf nanl nearbyint "
    "nearbyintf nearbyintl nextafter nextafterf nextafterl nextdown nexttoward nexttowardf "
    "nexttowardl nextup nlink_t nrand48 nrand48_r nullptr_t obstack obstack_printf "
    "obstack_vprintf off_t on_exit open_memstream pclose perror pid_t popen posix_memalign "
    "posix_openpt pow powf powl printf program_invocation_name program_invocation_short_name "
    "pselect pthread_attr_t pthread_cond_t pthread_condattr_t pthread_key_t pthread_mutex_t "
    "pthread_mutexattr_t pthread_once_t pthread_t ptrdiff_t ptsname ptsname_r putc putc_unlocked "
    "putchar putchar_unlocked putenv puts putw qecvt qecvt_r qfcvt qfcvt_r qgcvt qsort qsort_r "
    "quick_exit rand rand_r random random_data random_r realloc reallocarray reallocf realpath "
    "register_t remainder remainderf remainderl remove remquo remquof remquol rename renameat "
    "renameat2 rewind rindex rint rintf rintl round roundeven roundf roundl rpmatch sbintime_t "
    "scalb scalbln scalblnf scalblnl scalbn scalbnf scalbnl scanf sched_param secure_getenv "
    "seed48 seed48_r select setbuf setbuffer setenv setlinebuf setpayload setpayloadsig setstate "
    "setstate_r setvbuf sigabbrev_np sigdescr_np signgam significand sigset_t sin sincos sinf "
    "sinh sinhf sinhl sinl siprintf siscanf size_t sniprintf snprintf space sprintf sqrt sqrtf "
    "sqrtl srand srand48 srand48_r srandom srandom_r sscanf ssize_t std stderr stdin stdout "
    "stpcpy stpncpy strcasecmp strcasecmp_l strcat strchr strcmp strcoll strcoll_l strcpy strcspn "
    "strdup strerror strerror_l strerror_r strerrordesc_np strerrorname_np strfromd strfromf "
    "strfromf32 strfromf32x strfromf64 strfromf64x strfroml strfry strlcat strlcpy strlen strlwr "
    "strncasecmp strncasecmp_l strncat strncmp strncpy strndup strnlen strnstr strpbrk strrchr "
    "strsep strsignal strspn strstr strtod strtod_l strtof strtof32 strtof32_l strtof32x "
    "strtof32x_l strtof64 strtof64_l strtof64x strtof64x_l strtof_l strtok strtok_r strtol "
    "strtol_l strtold strtold_l strtoll strtoll_l strtoq strtoul strtoul_l strtoull strtoull_l "
    "strtouq strupr strverscmp strxfrm strxfrm_l suboptarg suseconds_t system tan tanf tanh tanhf "
    "tanhl tanl tempnam tgamma tgammaf tgammal time_t timer_t timespec timeval timingsafe_bcmp "
    "timingsafe_memcmp tmpfile tmpfile64 tmpnam tmpnam_r totalorder totalordermag trunc truncf "
    "truncl u_char u_int u_int16_t u_int32_t u_int64_t u_int8_t u_long u_register_t u_short "
    "ufromfp ufromfpx uid_t uint uint16_t uint32_t uint64_t uint8_t uint_fast16_t uint_fast32_t "
    "uint_fast64_t uint_fast8_t uint_least16_t uint_least32_t uint_least64_t uint_least8_t "
    "uintmax_t uintptr_t ulong ungetc unlockpt unsetenv useconds_t ushort utoa va_list valloc "
    "vasiprintf vasniprintf vasnprintf vasprintf vdiprintf vdprintf vfiprintf vfiscanf vfprintf "
    "vfscanf viprintf viscanf vprintf vscanf vsiprintf vsiscanf vsniprintf vsnprintf vsprintf "
    "vsscanf wcstombs wctomb wint_t y0 y0f y1 y1f yn ynf ";
// clang-format on

}  // namespace

bool is_cxx_keyword(std::string_view name) {
  static const auto words = word_set(kKeywords);
  return words.count(name) != 0;
}

bool is_header_macro(std::string_view name) {
  static const auto words = word_set(kMacros);
  return words.count(name) != 0;
}

bool is_global_c_name(std::string_view name) {
  static const auto words = word_set(kGlobalNames);
  return words.count(name) != 0;
}

}  // namespace impactgen
