//! Functions compiled twice, for the baseline x86-64 and for AVX2, and run in the
//! version the CPU supports (the choice is a cached feature test, a few nanoseconds).
//!
//! The two versions compute the same bits: Rust never contracts `a * b + c` into a
//! fused multiply-add, so a wider target changes only which instructions carry the same
//! IEEE operations (three-operand forms, fewer register copies, the sine and cosine
//! lanes of [`crate::trig`] four at a time instead of two).

/// `pub fn name(args) -> ret` whose body is `body(args)` (an `#[inline(always)]`
/// function, so that it is compiled inside each version), run as AVX2 code where the
/// CPU has AVX2.
macro_rules! with_avx2 {
    (
        $(#[$meta:meta])*
        $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? = $body:path;
    ) => {
        $(#[$meta])*
        $vis fn $name($($arg: $ty),*) $(-> $ret)? {
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx2")]
                unsafe fn avx2($($arg: $ty),*) $(-> $ret)? {
                    $body($($arg),*)
                }
                if std::arch::is_x86_feature_detected!("avx2") {
                    // SAFETY: the CPU supports AVX2 (checked just above).
                    return unsafe { avx2($($arg),*) };
                }
            }
            $body($($arg),*)
        }
    };
}

pub(crate) use with_avx2;
