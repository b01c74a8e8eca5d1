//! Functions compiled once per target feature set and run in the version the CPU
//! supports (the choice is a cached feature test, a few nanoseconds).
//!
//! The versions compute the same bits: Rust never contracts `a * b + c` into a fused
//! multiply-add, so a wider target changes only which instructions carry the same IEEE
//! operations (three-operand forms, fewer register copies, wider vector lanes).

/// ```text
/// multiversion! {
///     targets = ["avx512f", "avx2"];
///     /// docs
///     pub fn name(args) -> ret = body, baseline name_baseline;
/// }
/// ```
/// defines `name(args)`, which runs `body(args)` (an `#[inline(always)]` function, so
/// that it is compiled inside each version) compiled for the first of `targets` the CPU
/// has, else `name_baseline(args)`: the body for the baseline target, a function of
/// its own (`#[inline(never)]`, so that the dispatcher's stack frame does not hold a
/// copy of a large body's in unoptimized builds; tests call it to compare versions).
macro_rules! multiversion {
    (@each [] $params:tt $args:tt $ret:tt $body:path) => {};
    (@each [$feature:tt $(, $rest:tt)*] ($($p:tt)*) ($($a:tt)*) ($($r:tt)*) $body:path) => {
        if std::arch::is_x86_feature_detected!($feature) {
            #[target_feature(enable = $feature)]
            unsafe fn with_feature($($p)*) $($r)* {
                $body($($a)*)
            }
            // SAFETY: the CPU supports the feature (checked just above).
            return unsafe { with_feature($($a)*) };
        }
        $crate::dispatch::multiversion!(@each [$($rest),*] ($($p)*) ($($a)*) ($($r)*) $body);
    };
    (
        targets = [$($feature:tt),+ $(,)?];
        $(#[$meta:meta])*
        $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? = $body:path, baseline $baseline:ident;
    ) => {
        $(#[$meta])*
        $vis fn $name($($arg: $ty),*) $(-> $ret)? {
            #[cfg(target_arch = "x86_64")]
            $crate::dispatch::multiversion!(@each [$($feature),+] ($($arg: $ty),*) ($($arg),*) ($(-> $ret)?) $body);
            $baseline($($arg),*)
        }

        #[doc = concat!("[`", stringify!($name), "`] compiled for the baseline target.")]
        #[inline(never)]
        fn $baseline($($arg: $ty),*) $(-> $ret)? {
            $body($($arg),*)
        }
    };
}

pub(crate) use multiversion;
