//! The RoboWalk design and its derived geometry and mass model (docs/model.md §5).
//!
//! Each robot leg is a two-link chain from the rail-arc centre **O** (pelvis-fixed) to
//! the robot ankle **E** (shoe-fixed). Design parameters, the same for both legs:
//! `L = |O K|` (K the robot knee), `r = |K E|` (lower link), `R` the rail-arc radius,
//! `θopt` the angle at O between the ray O→K and the ray O→B₁ to the first bearing.
//! The second bearing is a further `θR` (fixed, 30°) behind. Both bearings lie on
//! the arc, so by the law of cosines (paper Eqs. 29–30)
//! `LL₁ = |K B₁| = √(L² + R² − 2 L R cos θopt)`, `LL₂ = √(L² + R² − 2 L R cos(θopt + θR))`.
//!
//! Mass model (paper Table 1): the upper link (m₁ = 3 kg) is two slender rods K→B₁ and
//! K→B₂ sharing the mass in proportion to length; the lower link (m₂ = 1 kg) is a
//! uniform rod K→E. So `R` and `θopt` reach the dynamics only through the upper link's
//! COM and inertia — a property of the model, not a bug.

use crate::error::{Error, Result};
use crate::simd::{Real, V2};
use crate::spatial::Vec2;
use crate::trig;

/// Settings of the device that the optimizer does not change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeviceSettings {
    /// Angle at O between the two bearings (rad; default 30°).
    pub theta_r: f64,
    /// Upper-link mass (kg; default 3).
    pub m1: f64,
    /// Lower-link mass (kg; default 1).
    pub m2: f64,
}

impl Default for DeviceSettings {
    fn default() -> Self {
        DeviceSettings {
            theta_r: 30f64.to_radians(),
            m1: 3.0,
            m2: 1.0,
        }
    }
}

impl DeviceSettings {
    /// Checks θ_R and the masses.
    pub fn validate(&self) -> Result<()> {
        if !(self.theta_r > 0.0 && self.theta_r < std::f64::consts::PI) {
            return Err(Error::Config(format!(
                "theta_R = {}° must lie in (0°, 180°)",
                self.theta_r.to_degrees()
            )));
        }
        for (name, m) in [("m1", self.m1), ("m2", self.m2)] {
            if !(m >= 0.0 && m.is_finite()) {
                return Err(Error::Config(format!("{name} = {m} kg must be finite and ≥ 0")));
            }
        }
        Ok(())
    }
}

/// One design: the paper's four parameters, plus the optional attachment offsets of
/// docs/model.md §12 (zero = the default attachment points).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Design {
    /// `L` (m).
    pub l: f64,
    /// `r` (m).
    pub r: f64,
    /// `R` (m).
    pub big_r: f64,
    /// `θopt` (rad).
    pub theta_opt: f64,
    /// Offset of O from its default, pelvis frame (m).
    pub o_offset: Vec2,
    /// Offset of E from its default along each foot's x axis (m).
    pub e_offset: f64,
}

impl Design {
    /// The paper's "intuitive" design before optimization: L 0.55, r 0.55, R 0.20, θopt 30°.
    pub fn intuitive() -> Design {
        Design::new(0.55, 0.55, 0.20, 30f64.to_radians())
    }

    /// A design at the default attachment points.
    pub fn new(l: f64, r: f64, big_r: f64, theta_opt: f64) -> Design {
        Design {
            l,
            r,
            big_r,
            theta_opt,
            o_offset: Vec2::ZERO,
            e_offset: 0.0,
        }
    }

    /// From a design vector `[L, r, R, θopt]` or `[L, r, R, θopt, O dx, O dy, E dx]`.
    pub fn from_vector(x: &[f64]) -> Result<Design> {
        match x.len() {
            4 => Ok(Design::new(x[0], x[1], x[2], x[3])),
            7 => Ok(Design {
                o_offset: Vec2::new(x[4], x[5]),
                e_offset: x[6],
                ..Design::new(x[0], x[1], x[2], x[3])
            }),
            n => Err(Error::Config(format!(
                "a design vector has 4 entries [L, r, R, theta_opt] or 7 (with O dx, O dy, E dx), got {n}"
            ))),
        }
    }

    /// `true` when the attachment points are moved from their defaults.
    #[inline]
    pub fn has_offsets(&self) -> bool {
        self.o_offset != Vec2::ZERO || self.e_offset != 0.0
    }

    /// Checks the lengths are positive and everything is finite.
    pub fn validate(&self) -> Result<()> {
        let named = [
            ("L (m)", self.l),
            ("r (m)", self.r),
            ("R (m)", self.big_r),
            ("theta_opt (rad)", self.theta_opt),
            ("O dx (m)", self.o_offset.x),
            ("O dy (m)", self.o_offset.y),
            ("E dx (m)", self.e_offset),
        ];
        for (name, v) in named {
            if !v.is_finite() {
                return Err(Error::Config(format!("design {name} = {v} must be finite")));
            }
        }
        for (name, v) in [("L", self.l), ("r", self.r), ("R", self.big_r)] {
            if v <= 0.0 {
                return Err(Error::Config(format!("design {name} = {v} m must be positive")));
            }
        }
        Ok(())
    }
}

/// Everything per design that the per-sample equations need, computed once.
///
/// Upper-link quantities are in the link's own basis `(e₁, e₁')`, with `e₁ = u(θ₁)`
/// the unit vector O→K and `e₁' = ẑ × e₁`: a bearing at angle `θ₁ − φ` sits at
/// `R (cos φ, −sin φ)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegGeometry {
    /// `L` (m).
    pub l: f64,
    /// `r` (m).
    pub r: f64,
    /// `R` (m).
    pub big_r: f64,
    /// `LL₁ = |K B₁|` (m).
    pub ll1: f64,
    /// `LL₂ = |K B₂|` (m).
    pub ll2: f64,
    /// Upper-link COM relative to O in `(e₁, e₁')` coordinates (m).
    pub g1: Vec2,
    /// Upper-link moment of inertia about its COM (kg·m²).
    pub i1: f64,
    /// Lower-link moment of inertia about its COM (kg·m², `m₂ r²/12`).
    pub i2: f64,
    /// Upper-link mass (kg).
    pub m1: f64,
    /// Lower-link mass (kg).
    pub m2: f64,
    /// Bearing directions from O in `(e₁, e₁')` coordinates (unit vectors).
    pub bearing1: Vec2,
    /// See `bearing1`.
    pub bearing2: Vec2,
}

impl LegGeometry {
    /// The geometry and mass model of `design`: [`link_geometry`] of its lengths and
    /// bearing angles (their sines and cosines by [`trig::sin_cos`], whose bits the
    /// batched cost's vector lanes give too).
    pub fn new(design: &Design, device: &DeviceSettings) -> LegGeometry {
        let (l, r, big_r) = (design.l, design.r, design.big_r);
        let angles = [design.theta_opt, design.theta_opt + device.theta_r];
        let g = link_geometry(l, r, big_r, angles.map(|phi| swap(trig::sin_cos(phi))), device);
        LegGeometry {
            l,
            r,
            big_r,
            ll1: g.ll1,
            ll2: g.ll2,
            g1: g.g1.vec2(),
            i1: g.i1,
            i2: g.i2,
            m1: device.m1,
            m2: device.m2,
            bearing1: g.bearing1.vec2(),
            bearing2: g.bearing2.vec2(),
        }
    }
}

/// `(b, a)` of `(a, b)`.
fn swap((a, b): (f64, f64)) -> (f64, f64) {
    (b, a)
}

/// The link quantities of a [`LegGeometry`] that depend on the design, per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkGeometry<T> {
    /// `LL₁`, `LL₂` (m).
    pub ll1: T,
    /// See `ll1`.
    pub ll2: T,
    /// Upper-link COM relative to O in `(e₁, e₁')` coordinates (m).
    pub g1: V2<T>,
    /// Link moments of inertia about their COMs (kg·m²).
    pub i1: T,
    /// See `i1`.
    pub i2: T,
    /// Bearing directions from O in `(e₁, e₁')` coordinates (unit vectors).
    pub bearing1: V2<T>,
    /// See `bearing1`.
    pub bearing2: V2<T>,
}

/// The link geometry of lengths `l`, `r`, `big_r` (per lane) with the bearings at
/// `φ₁ = θopt` and `φ₂ = θopt + θR`, given as `[(cos φ₁, sin φ₁), (cos φ₂, sin φ₂)]`:
/// the one implementation of [`LegGeometry::new`] (`T = f64`) and of the batched cost's
/// eight designs at once (the same IEEE operations lane by lane, so the same bits).
#[inline(always)]
pub fn link_geometry<T: Real>(
    l: T,
    r: T,
    big_r: T,
    [(c1, s1), (c2, s2)]: [(T, T); 2],
    device: &DeviceSettings,
) -> LinkGeometry<T> {
    let bearing1 = V2 { x: c1, y: -s1 };
    let bearing2 = V2 { x: c2, y: -s2 };
    let k = V2 {
        x: l,
        y: T::splat(0.0),
    };
    let (ll1, ll2) = (bearing_distance(l, big_r, c1), bearing_distance(l, big_r, c2));
    let rods = [(k, bearing1.scale(big_r), ll1), (k, bearing2.scale(big_r), ll2)];
    let (g1, i1) = two_rod_inertia(device.m1, rods);
    LinkGeometry {
        ll1,
        ll2,
        g1,
        i1,
        i2: T::splat(device.m2) * r * r / T::splat(12.0),
        bearing1,
        bearing2,
    }
}

/// `|K B| = √(L² + R² − 2 L R cos φ)` (law of cosines) for a bearing at angle `φ`.
#[inline(always)]
fn bearing_distance<T: Real>(l: T, big_r: T, cos_phi: T) -> T {
    (l * l + big_r * big_r - T::splat(2.0) * l * big_r * cos_phi).sqrt()
}

/// COM and moment of inertia about it of `mass` shared by slender rods (end points and
/// lengths given) in proportion to their lengths; where the lengths add up to `≤ 0`,
/// the first rod's start and no inertia.
#[inline(always)]
fn two_rod_inertia<T: Real>(mass: f64, rods: [(V2<T>, V2<T>, T); 2]) -> (V2<T>, T) {
    let s = T::splat;
    let total = rods[0].2 + rods[1].2;
    let mut com = V2 { x: s(0.0), y: s(0.0) };
    for (a, b, len) in rods {
        com = com + (a + b).scale(s(0.5 * mass) * len / total);
    }
    let com = com.scale(s(1.0 / mass.max(f64::MIN_POSITIVE)));
    let mut inertia = [s(0.0); 2];
    for (i, (a, b, len)) in rods.into_iter().enumerate() {
        let m = s(mass) * len / total;
        let off = (a + b).scale(s(0.5)) - com;
        inertia[i] = m * (len * len / s(12.0) + off.dot(off));
    }
    // `total ≤ 0` (with NaN not `≤ 0`).
    let none = total.lt(s(0.0)) | (total.finite() & !total.gt(s(0.0)));
    let start = rods[0].0;
    (
        V2 {
            x: T::select(none, start.x, com.x),
            y: T::select(none, start.y, com.y),
        },
        T::select(none, s(0.0), inertia[0] + inertia[1]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deg(d: f64) -> f64 {
        d.to_radians()
    }

    #[test]
    fn ll1_ll2_reproduce_the_papers_tables_to_their_rounding() {
        let device = DeviceSettings::default();
        // Table 5 (HMIL): L 0.44, R 0.30, θopt 34° → LL₁ 0.26, LL₂ 0.40 (0.254, 0.41 exact).
        let g = LegGeometry::new(&Design::new(0.44, 0.46, 0.30, deg(34.0)), &device);
        assert!((g.ll1 - 0.254).abs() < 5e-4 && (g.ll1 - 0.26).abs() <= 0.0075);
        assert!((g.ll2 - 0.41).abs() < 5e-3 && (g.ll2 - 0.40).abs() <= 0.0125);
        // Table 4 (whole gait): L 0.30, R 0.32, θopt 20° → LL₁ 0.11, LL₂ 0.26.
        let g = LegGeometry::new(&Design::new(0.30, 0.71, 0.32, deg(20.0)), &device);
        assert!((g.ll1 - 0.109).abs() < 5e-4 && (g.ll1 - 0.11).abs() <= 0.005);
        assert!((g.ll2 - 0.263).abs() < 5e-4 && (g.ll2 - 0.26).abs() <= 0.005);
        // Table 3 (per sample): L 0.45, R 0.51, θopt 28.4° → LL₁ 0.24, LL₂ 0.47.
        let g = LegGeometry::new(&Design::new(0.45, 0.45, 0.51, deg(28.4)), &device);
        assert!((g.ll1 - 0.24).abs() <= 0.005);
        assert!((g.ll2 - 0.47).abs() <= 0.01);
    }

    #[test]
    fn law_of_sines_holds_in_both_bearing_triangles() {
        // Paper Eqs. 29–30: sin θopt / LL₁ = sin θ_LL1 / R, θ_LL1 the angle at K.
        let device = DeviceSettings::default();
        for &(l, big_r, t) in &[(0.44, 0.30, 34.0), (0.3, 0.32, 20.0), (0.6, 0.5, 12.0)] {
            let d = Design::new(l, 0.5, big_r, deg(t));
            let g = LegGeometry::new(&d, &device);
            let k = Vec2::new(l, 0.0);
            for (b, ll, angle) in [
                (g.bearing1, g.ll1, d.theta_opt),
                (g.bearing2, g.ll2, d.theta_opt + device.theta_r),
            ] {
                let bk = b * big_r - k;
                let ko = -k;
                let angle_at_k = (bk.cross(ko).abs()).atan2(bk.dot(ko));
                assert!((angle.sin() / ll - angle_at_k.sin() / big_r).abs() < 1e-12);
                assert!(((b * big_r - k).norm() - ll).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn upper_link_inertia_equals_summed_rod_inertias() {
        // About any point P: I_P = Σ m_i (ℓ_i²/12 + |mid_i − P|²); check at O against the
        // parallel-axis form I_G + m |G − O|².
        let device = DeviceSettings::default();
        let d = Design::new(0.5, 0.5, 0.25, deg(25.0));
        let g = LegGeometry::new(&d, &device);
        let k = Vec2::new(d.l, 0.0);
        let total = g.ll1 + g.ll2;
        let about_o: f64 = [(g.bearing1, g.ll1), (g.bearing2, g.ll2)]
            .iter()
            .map(|(b, ll)| {
                let m = device.m1 * ll / total;
                m * (ll * ll / 12.0 + ((k + *b * d.big_r) * 0.5).norm_squared())
            })
            .sum();
        assert!((about_o - (g.i1 + device.m1 * g.g1.norm_squared())).abs() < 1e-12);
    }
}
