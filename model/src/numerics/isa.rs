//! The instruction sets the hot paths are compiled for, their detection at
//! run time, and the crate's one dispatch onto them.
//!
//! # One dispatch per entry
//! Each computation that a user of the crate calls and that pays for a
//! wider instruction set is a kernel (the crate's `Kernel` trait): the
//! closed loop's integration ([`crate::sim::ClosedLoop::advance_to`]), the
//! ensemble's chunk of lane groups ([`crate::sim::Ensemble::advance_to`]),
//! and, because users of the crate call them on their own (a plant or a
//! controller simulated alone), [`crate::physics::Plant::advance`] and
//! [`crate::control::Controller::evaluate`]. The dispatch (`InstructionSet::run`,
//! and `run_preferred` for the preferred set) calls the kernel through one
//! function per instruction set, the only `#[target_feature]` functions of
//! the crate. The hot code below a kernel is `#[inline(always)]`, so it is
//! compiled into each copy with that copy's features; what stays out of
//! line (the baseline's derivative, `std`'s transcendental functions, small
//! helpers) runs as compiled for the baseline. Nothing below a kernel
//! checks the processor again: a kernel calls the `_in`/`_at_heading` forms
//! of the others, never their entries.
//!
//! # The same bits on every instruction set
//! Rust never contracts `a b + c` into a fused multiply-add on its own, and
//! `+ - * /` and `sqrt` are correctly rounded in every SIMD width, so a
//! copy compiled with AVX2 and FMA or AVX-512 computes the baseline's bits
//! (three-operand forms and wider registers, the same operations). The
//! AVX2 copy of the ensemble's chunk also changes its number type (the
//! packed [`crate::numerics::lanes`] `AvxLanes`), bit for bit as well.
//!
//! On architectures other than x86-64 there is only the baseline.

/// The instruction set a kernel is compiled for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum InstructionSet {
    /// Baseline of the target (x86-64: SSE2).
    Baseline,
    /// AVX2 and FMA (4 `f64` per register).
    Avx2,
    /// AVX-512 F, DQ and VL (8 `f64` per register).
    Avx512,
}

impl InstructionSet {
    /// Every instruction set, narrowest first.
    pub const ALL: [InstructionSet; 3] = [Self::Baseline, Self::Avx2, Self::Avx512];

    /// True if this processor can run the kernels compiled for `self`.
    pub fn is_supported(self) -> bool {
        match self {
            Self::Baseline => true,
            #[cfg(target_arch = "x86_64")]
            Self::Avx2 => is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma"),
            #[cfg(target_arch = "x86_64")]
            Self::Avx512 => {
                is_x86_feature_detected!("avx512f")
                    && is_x86_feature_detected!("avx512dq")
                    && is_x86_feature_detected!("avx512vl")
            }
            #[cfg(not(target_arch = "x86_64"))]
            _ => false,
        }
    }

    /// The widest supported instruction set.
    pub fn detected() -> Self {
        Self::ALL
            .into_iter()
            .rev()
            .find(|isa| isa.is_supported())
            .unwrap_or(Self::Baseline)
    }

    /// The instruction set the kernels run with unless told otherwise: AVX2
    /// if the processor has it, else the baseline. AVX-512 is not the
    /// default even where the processor has it: where it was measured, the
    /// ensemble's AVX-512 kernel ran slower than its AVX2 one, which flies
    /// the packed `AvxLanes` where the AVX-512 one leaves the packing of
    /// [`crate::numerics::lanes::Lanes`] to LLVM, which does it only in part
    /// (docs/performance.md has the figures). It can be chosen with
    /// [`crate::sim::Ensemble::set_instruction_set`].
    pub fn preferred() -> Self {
        if Self::Avx2.is_supported() {
            Self::Avx2
        } else {
            Self::Baseline
        }
    }

    /// Every supported instruction set, narrowest first.
    pub fn supported() -> Vec<Self> {
        Self::ALL.into_iter().filter(|isa| isa.is_supported()).collect()
    }

    /// A short name: `baseline`, `avx2`, `avx512`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Baseline => "baseline",
            Self::Avx2 => "avx2",
            Self::Avx512 => "avx512",
        }
    }

    /// Runs `kernel` in its copy compiled for `self`, or for the baseline if
    /// this processor lacks `self` (the same result: see the module
    /// documentation). The one dispatch of the crate.
    // Outside the tests (which fly every copy through it) nothing runs a kernel
    // on a chosen set: the ensemble uses the per-lane-type forms below.
    #[cfg_attr(not(test), allow(dead_code))]
    #[allow(unsafe_code)] // calling the `target_feature` copies, after the check that allows it
    #[inline(always)]
    pub(crate) fn run<K: Kernel>(self, kernel: K) -> K::Output {
        #[cfg(target_arch = "x86_64")]
        {
            if self == Self::Avx512 && self.is_supported() {
                // SAFETY: the processor has AVX-512 F, DQ and VL (checked just
                // above) and so AVX2 and FMA, every feature `on_avx512` enables.
                return unsafe { on_avx512(kernel) };
            }
            if self == Self::Avx2 && self.is_supported() {
                // SAFETY: the processor has AVX2 and FMA (checked just above),
                // the features `on_avx2` enables.
                return unsafe { on_avx2(kernel) };
            }
        }
        on_baseline(kernel)
    }

    /// [`InstructionSet::run`] of [`InstructionSet::preferred`], with one
    /// check of the processor rather than two: the dispatch of the entries
    /// called once per step (the closed loop, the plant, the controller).
    /// As [`Self::run`], for a kernel whose data need no AVX2 (the plain lane
    /// types): the AVX-512 copy where `self` is AVX-512 and the processor has
    /// it, else the baseline's. No AVX2 copy of `kernel` is compiled.
    #[allow(unsafe_code)] // calling the `target_feature` copy, after the check that allows it
    #[inline(always)]
    pub(crate) fn run_without_avx2<K: Kernel>(self, kernel: K) -> K::Output {
        #[cfg(target_arch = "x86_64")]
        if self == Self::Avx512 && self.is_supported() {
            // SAFETY: the processor has AVX-512 F, DQ and VL (checked just
            // above) and so AVX2 and FMA, every feature `on_avx512` enables.
            return unsafe { on_avx512(kernel) };
        }
        on_baseline(kernel)
    }

    /// `kernel`'s AVX2 copy alone (for a kernel on the AVX2 lane type, whose
    /// values exist only where the processor has AVX2): no other copy of it
    /// is compiled.
    ///
    /// # Safety
    /// The processor has AVX2 and FMA (the caller holds an [`Avx2`], or
    /// values made with one).
    #[cfg(target_arch = "x86_64")]
    #[allow(unsafe_code)]
    #[inline(always)]
    pub(crate) unsafe fn run_avx2<K: Kernel>(kernel: K) -> K::Output {
        // SAFETY: the caller guarantees AVX2 and FMA, the features `on_avx2` enables.
        unsafe { on_avx2(kernel) }
    }

    #[allow(unsafe_code)] // calling the `target_feature` copy, after the check that allows it
    #[inline(always)]
    pub(crate) fn run_preferred<K: Kernel>(kernel: K) -> K::Output {
        #[cfg(target_arch = "x86_64")]
        if Self::Avx2.is_supported() {
            // SAFETY: the processor has AVX2 and FMA (checked just above),
            // the features `on_avx2` enables.
            return unsafe { on_avx2(kernel) };
        }
        on_baseline(kernel)
    }
}

/// An instruction set that this processor has: what a [`Kernel`] is told it
/// runs with. Made only after the check, by the dispatch
/// ([`InstructionSet::run`], [`InstructionSet::run_preferred`]) or by
/// [`Supported::check`], so holding one proves the check (the ensemble
/// relies on it to make its AVX lane values: [`Supported::avx2`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Supported(InstructionSet);

impl Supported {
    /// `isa` if this processor has it (the check the dispatch makes), for
    /// the code that prepares a kernel's data outside the dispatch (the
    /// ensemble lays its lane groups out for the instruction set they will
    /// fly with).
    pub(crate) fn check(isa: InstructionSet) -> Option<Self> {
        isa.is_supported().then_some(Self(isa))
    }

    /// The baseline, which every processor of the target has.
    pub(crate) const BASELINE: Self = Self(InstructionSet::Baseline);

    /// The instruction set.
    #[inline(always)]
    pub(crate) fn get(self) -> InstructionSet {
        self.0
    }

    /// The proof that this processor runs AVX2 and FMA instructions: some
    /// for [`InstructionSet::Avx2`] and [`InstructionSet::Avx512`] (whose
    /// check includes them), none for the baseline.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub(crate) fn avx2(self) -> Option<Avx2> {
        match self.0 {
            InstructionSet::Baseline => None,
            InstructionSet::Avx2 | InstructionSet::Avx512 => Some(Avx2(())),
        }
    }
}

/// Proof that this processor has AVX2 and FMA: made only from a
/// [`Supported`] of AVX2 or AVX-512 ([`Supported::avx2`]), so holding one
/// proves the check. What every value of the AVX2 lane type
/// (`numerics::lanes::avx::AvxLanes`) is made with. x86-64 only.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Avx2(());

/// A computation compiled once per instruction set and run through
/// [`InstructionSet::run`]. `run` must be `#[inline(always)]`, and so must
/// the hot code it calls: code inherits the features of a copy only by
/// being inlined into it (a function left out of line, generic or not, is
/// compiled for the baseline).
pub(crate) trait Kernel {
    /// What the computation returns.
    type Output;
    /// The computation, for the instruction set `isa` it is compiled for
    /// (a constant in each copy, so a branch on it costs nothing).
    fn run(self, isa: Supported) -> Self::Output;
}

/// `kernel` compiled for AVX-512 F, DQ and VL (with AVX2 and FMA).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2,fma")]
fn on_avx512<K: Kernel>(kernel: K) -> K::Output {
    kernel.run(Supported(InstructionSet::Avx512))
}

/// `kernel` compiled for AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn on_avx2<K: Kernel>(kernel: K) -> K::Output {
    kernel.run(Supported(InstructionSet::Avx2))
}

/// `kernel` compiled for the target's baseline; out of line, so that every
/// kernel has one baseline copy as it has one per other instruction set.
#[inline(never)]
fn on_baseline<K: Kernel>(kernel: K) -> K::Output {
    kernel.run(Supported(InstructionSet::Baseline))
}

#[cfg(test)]
mod tests {
    use super::{InstructionSet, Kernel, Supported};

    struct WhichCopy;

    impl Kernel for WhichCopy {
        type Output = InstructionSet;
        #[inline(always)]
        fn run(self, isa: Supported) -> InstructionSet {
            isa.get()
        }
    }

    #[test]
    fn a_kernel_runs_in_the_copy_asked_for_when_supported_else_the_baseline() {
        for isa in InstructionSet::ALL {
            let ran = isa.run(WhichCopy);
            if isa.is_supported() {
                assert_eq!(ran, isa);
            } else {
                assert_eq!(ran, InstructionSet::Baseline);
            }
        }
        assert_eq!(InstructionSet::run_preferred(WhichCopy), InstructionSet::preferred());
        assert!(InstructionSet::preferred() <= InstructionSet::detected());
        assert!(InstructionSet::supported().contains(&InstructionSet::Baseline));
    }
}
