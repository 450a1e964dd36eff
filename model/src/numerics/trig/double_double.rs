//! The tests' reference: `atan2` and `asin` in double-double arithmetic
//! (an unevaluated sum `hi + lo` of two `f64`, about 106 bits), from the
//! Taylor series of `atan` after exact-in-double-double argument
//! reductions. Independent of the code under test: no constant, polynomial or
//! sector of [`super`] is used (`pi/2` itself is `2 atan(1)` here).

/// `hi + lo`, `|lo| <= ulp(hi) / 2`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Dd {
    pub(super) hi: f64,
    pub(super) lo: f64,
}

/// `a + b` as `s + e` exactly (Knuth's two-sum).
fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    Dd { hi: s, lo: e }
}

/// `a + b` as `s + e` exactly, for `|a| >= |b|`.
fn quick_two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd { hi: s, lo: b - (s - a) }
}

impl Dd {
    pub(super) fn from(x: f64) -> Self {
        Dd { hi: x, lo: 0.0 }
    }
    pub(super) fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.hi, o.hi);
        let t = two_sum(self.lo, o.lo);
        let u = quick_two_sum(s.hi, s.lo + t.hi);
        quick_two_sum(u.hi, u.lo + t.lo)
    }
    pub(super) fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
    pub(super) fn sub(self, o: Dd) -> Dd {
        self.add(o.neg())
    }
    pub(super) fn mul(self, o: Dd) -> Dd {
        // The exact product of the high parts through a fused multiply-add.
        let p = self.hi * o.hi;
        let e = self.hi.mul_add(o.hi, -p);
        quick_two_sum(p, e + (self.hi * o.lo + self.lo * o.hi))
    }
    pub(super) fn div(self, o: Dd) -> Dd {
        // Three quotient digits, each from the remainder of the previous.
        let q1 = self.hi / o.hi;
        let r = self.sub(o.mul(Dd::from(q1)));
        let q2 = r.hi / o.hi;
        let r = r.sub(o.mul(Dd::from(q2)));
        let q3 = r.hi / o.hi;
        quick_two_sum(q1, q2).add(Dd::from(q3))
    }
    pub(super) fn sqrt(self) -> Dd {
        if self.hi == 0.0 {
            return Dd::from(0.0);
        }
        // One Newton step from the f64 root doubles its 53 bits.
        let s = Dd::from(self.hi.sqrt());
        s.add(self.sub(s.mul(s)).div(s.add(s)))
    }
}

/// `atan(t)` for `t >= 0`.
fn atan_nonnegative(t: Dd) -> Dd {
    if t.hi > 1.0 {
        return half_pi().sub(atan_nonnegative(Dd::from(1.0).div(t)));
    }
    // atan(t) = 2 atan(t / (1 + sqrt(1 + t^2))), three times: t <= tan(pi/32).
    let one = Dd::from(1.0);
    let mut t = t;
    for _ in 0..3 {
        t = t.div(one.add(one.add(t.mul(t)).sqrt()));
    }
    let t2 = t.mul(t);
    let (mut sum, mut power) = (Dd::from(0.0), t);
    for k in 0..40 {
        let term = power.div(Dd::from((2 * k + 1) as f64));
        sum = if k % 2 == 0 { sum.add(term) } else { sum.sub(term) };
        power = power.mul(t2);
    }
    let eight = Dd::from(8.0);
    sum.mul(eight)
}

/// `pi/2 = 2 atan(1)`.
fn half_pi() -> Dd {
    atan_nonnegative(Dd::from(1.0)).mul(Dd::from(2.0))
}

/// `atan2(y, x)` for finite `y`, `x`, not both zero.
pub(super) fn atan2(y: f64, x: f64) -> Dd {
    let (a, b) = (Dd::from(x.abs()), Dd::from(y.abs()));
    // The quotient at most 1, so that it neither overflows nor is infinite.
    let alpha = if b.hi > a.hi {
        half_pi().sub(atan_nonnegative(a.div(b)))
    } else {
        atan_nonnegative(b.div(a))
    };
    let angle = if x < 0.0 {
        half_pi().add(half_pi()).sub(alpha)
    } else {
        alpha
    };
    if y < 0.0 { angle.neg() } else { angle }
}

/// `asin(x)` for `|x| <= 1`, as `atan(x / sqrt(1 - x^2))` with `1 - x^2` exact.
pub(super) fn asin(x: f64) -> Dd {
    let cos = Dd::from(1.0).sub(Dd::from(x).mul(Dd::from(x))).sqrt();
    if cos.hi == 0.0 {
        let h = half_pi();
        return if x < 0.0 { h.neg() } else { h };
    }
    let a = atan_nonnegative(Dd::from(x.abs()).div(cos));
    if x < 0.0 { a.neg() } else { a }
}
