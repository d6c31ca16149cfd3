//! The atmospheric wind field every cable element and the UAV fly in (docs/model.md §14): the mean
//! wind at the reference height scaled by a shear profile of the height, the paper's gust (uniform
//! in height, eq 26), seeded Dryden turbulence, and the vertical wind input.
//!
//! The field is a function of (t, height) only, evaluated wherever a model needs it: at every
//! node (lumped), at every quadrature point of the reference shape (Galerkin), at the UAV.

mod dryden;
pub mod rational;
pub mod rng;
pub mod turbulence;

use crate::loads::gust;
use crate::numerics::math;
use crate::params::{Fix, OperatingPoint, ParamError, Parameters, Setting, WindProfile};
use crate::signals::Inputs;
pub use turbulence::{Turbulence, TurbulenceSpec};

/// The mean-wind shear profile f(z): the mean horizontal wind at height z is f(z) · V̄_ref
/// (docs/model.md §14.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShearProfile {
    /// f = 1 at every height: the paper's uniform wind (power law with exponent 0).
    Uniform,
    /// f = (max(z, 0) / z_ref)^α.
    Power {
        /// α.
        exponent: f64,
        /// z_ref (m).
        reference_height: f64,
    },
    /// f = ln(max(z, z0) / z0) / ln(z_ref / z0): zero at and below the roughness length z0.
    Log {
        /// z0 (m).
        roughness_length: f64,
        /// z_ref (m).
        reference_height: f64,
    },
}

impl ShearProfile {
    /// The profile the parameters select.
    pub fn of(p: &Parameters) -> Self {
        match p.wind_profile {
            WindProfile::Power if p.wind_shear_exponent == 0.0 => ShearProfile::Uniform,
            WindProfile::Power => ShearProfile::Power {
                exponent: p.wind_shear_exponent,
                reference_height: p.wind_reference_height,
            },
            WindProfile::Log => ShearProfile::Log {
                roughness_length: p.wind_roughness_length,
                reference_height: p.wind_reference_height,
            },
        }
    }

    /// f(z) for the height `z` above the anchor (m).
    #[inline]
    pub fn factor(&self, z: f64) -> f64 {
        match *self {
            ShearProfile::Uniform => 1.0,
            ShearProfile::Power {
                exponent,
                reference_height,
            } => libm::pow(z.max(0.0) / reference_height, exponent),
            ShearProfile::Log {
                roughness_length,
                reference_height,
            } => {
                libm::log(z.max(roughness_length) / roughness_length)
                    / libm::log(reference_height / roughness_length)
            }
        }
    }
}

/// Checks the turbulence against the operating point (docs/model.md §14.3): the intensity scales
/// the mean wind at the start, so with no mean wind it would silently do nothing; and the grid must
/// resolve the correlation time L_w / V̄ of the vertical filter with ten samples.
pub fn validate_turbulence(p: &Parameters, op: &OperatingPoint) -> Result<(), ParamError> {
    if p.turbulence_intensity == 0.0 {
        return Ok(());
    }
    let v = op.wind_speed.abs();
    if v == 0.0 {
        return Err(ParamError::new(
            "turbulence_intensity",
            p.turbulence_intensity,
            "0 while wind_speed is 0 at the start (sigma_u = intensity * |wind_speed|; a \
             non-zero wind_speed works too)"
                .into(),
        )
        .with_fixes(vec![no_turbulence()]));
    }
    check_turbulence_grid(p, v)
}

/// The part of [`validate_turbulence`] that depends on the inputs: the grid must resolve the
/// vertical correlation time at the mean wind `wind_speed`, turbulence_sample_period ≤
/// L_u / (20 |V̄|). [`crate::Simulation::advance`] checks it at both ends of every step, so a
/// wind raised mid-run past it is refused (the grid is fixed once the run starts).
pub fn check_turbulence_grid(p: &Parameters, wind_speed: f64) -> Result<(), ParamError> {
    let v = wind_speed.abs();
    if p.turbulence_intensity == 0.0 || v == 0.0 {
        return Ok(());
    }
    let longest = p.turbulence_length_scale / (20.0 * v);
    if p.turbulence_sample_period > longest {
        let shorter = Setting::at_most("turbulence_sample_period", longest);
        let in_range = crate::params::param_spec(shorter.name)
            .is_some_and(|spec| spec.check(shorter.value).is_ok());
        let fixes = in_range
            .then(|| Fix::set(shorter))
            .into_iter()
            .chain([no_turbulence()])
            .collect();
        return Err(ParamError::new(
            "turbulence_sample_period",
            p.turbulence_sample_period,
            format!(
                "> 0 and <= {longest:.4e} s = turbulence_length_scale / (20 |wind_speed|) for L_u = {} m at {v} m/s (ten samples per correlation time L_w/V of the vertical turbulence)",
                p.turbulence_length_scale
            ),
        )
        .with_fixes(fixes));
    }
    Ok(())
}

/// The fix that switches the turbulence off.
fn no_turbulence() -> Fix {
    Fix::set(Setting::equal("turbulence_intensity", 0.0))
}

/// σ_v / σ_u: 1, as MIL-HDBK-1797 and MIL-F-8785C give it at low altitude (σ_u = σ_v, both
/// above σ_w) and at every altitude above 2000 ft (docs/model.md §14.8).
pub const LATERAL_RATIO: f64 = 1.0;

/// The wind at one point in the mean wind's own axes (m/s): along it, across it (90° towards +z
/// from it, like the wind direction) and up.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WindComponents {
    /// f(z) V̄_ref + gust(t) + u′(t, z): [`WindField::at`]'s first component, bit for bit.
    pub along: f64,
    /// v′(t, z): 0 unless the field was built [`WindField::with_lateral`].
    pub lateral: f64,
    /// w_in + w′(t, z): [`WindField::at`]'s second component, bit for bit.
    pub vertical: f64,
}

/// The wind field of one model instance: the profile, and the turbulence generator when the
/// turbulence is on.
#[derive(Debug, Clone, PartialEq)]
pub struct WindField {
    profile: ShearProfile,
    /// Boxed: a model without turbulence carries one pointer.
    turbulence: Option<Box<Turbulence>>,
}

impl WindField {
    /// The field of `p` at the mean wind `mean_wind` at the reference height (the initial
    /// `wind_speed`, which sets σ_u = I · |V̄| and the convection speed of the turbulence).
    pub fn new(p: &Parameters, mean_wind: f64) -> Self {
        Self::build(p, mean_wind, false)
    }

    /// [`WindField::new`] with the lateral turbulence v′ (σ_v = σ_u, docs/model.md §14.8), for
    /// the three-dimensional models; u′ and w′ are the bits of [`WindField::new`]'s.
    pub fn with_lateral(p: &Parameters, mean_wind: f64) -> Self {
        Self::build(p, mean_wind, true)
    }

    fn build(p: &Parameters, mean_wind: f64, lateral: bool) -> Self {
        let sigma_u = p.turbulence_intensity * mean_wind.abs();
        let turbulence = (sigma_u > 0.0).then(|| {
            Box::new(Turbulence::new(&TurbulenceSpec {
                seed: p.turbulence_seed,
                sigma_u,
                sigma_w: p.turbulence_vertical_ratio * sigma_u,
                sigma_v: LATERAL_RATIO * sigma_u,
                lateral,
                length_scale: p.turbulence_length_scale,
                convection_speed: mean_wind.abs(),
                sample_period: p.turbulence_sample_period,
                top_height: p.cable_length,
                spectrum: p.turbulence_spectrum,
            }))
        });
        WindField {
            profile: ShearProfile::of(p),
            turbulence,
        }
    }

    /// The shear profile.
    pub fn profile(&self) -> &ShearProfile {
        &self.profile
    }

    /// Starts the turbulence's time grid at the experiment's start time `t0`
    /// ([`Turbulence::set_origin`]).
    pub fn set_origin(&mut self, t0: f64) {
        if let Some(turbulence) = self.turbulence.as_mut() {
            turbulence.set_origin(t0);
        }
    }

    /// The turbulence generator, if the turbulence is on.
    pub fn turbulence_mut(&mut self) -> Option<&mut Turbulence> {
        self.turbulence.as_deref_mut()
    }

    /// Whether the field is the paper's: the same at every height, no turbulence.
    pub fn is_uniform(&self) -> bool {
        self.profile == ShearProfile::Uniform && self.turbulence.is_none()
    }

    /// The mean wind at height `z` (no gust, no turbulence): f(z) V̄_ref, with the vertical input
    /// (m/s).
    #[inline]
    pub fn mean_at(&self, u: &Inputs, z: f64) -> [f64; 2] {
        let horizontal = match self.profile {
            ShearProfile::Uniform => u.wind_speed,
            profile => profile.factor(z) * u.wind_speed,
        };
        [horizontal, u.vertical_wind_speed]
    }

    /// The wind (horizontal, vertical) at time `t` and height `z` above the anchor (m/s):
    /// f(z) V̄_ref + gust(t) + u'(t, z), and w_in + w'(t, z) (docs/model.md §14.4).
    #[inline]
    pub fn at(&mut self, p: &Parameters, u: &Inputs, t: f64, z: f64) -> [f64; 2] {
        let [mean, vertical] = self.mean_at(u, z);
        let mut w = [mean + gust(p, t), vertical];
        if let Some(turbulence) = self.turbulence.as_mut() {
            let [tu, tw] = turbulence.at(t, z);
            w[0] += tu;
            w[1] += tw;
        }
        w
    }
}

impl WindField {
    /// [`WindField::at`] with the lateral component (docs/model.md §14.8): the three-dimensional
    /// models turn it into world axes with the wind direction.
    #[inline]
    /// The gust blows along the mean wind turned by `gust_direction` ψ_g (docs/model.md §15.5):
    /// along it g cos ψ_g, across it g sin ψ_g; ψ_g = 0 keeps the paper's sum, bit for bit.
    pub fn components_at(&mut self, p: &Parameters, u: &Inputs, t: f64, z: f64) -> WindComponents {
        let [mean, vertical] = self.mean_at(u, z);
        let [gust_along, gust_lateral] = turned_gust(p, t);
        let mut w = WindComponents {
            along: mean + gust_along,
            lateral: gust_lateral,
            vertical,
        };
        if let Some(turbulence) = self.turbulence.as_mut() {
            let [tu, tw, tv] = turbulence.at_3d(t, z);
            w.along += tu;
            w.vertical += tw;
            w.lateral = if p.gust_direction == 0.0 {
                tv
            } else {
                gust_lateral + tv
            };
        }
        w
    }
}

/// The gust of eq (26) in the mean wind's axes (along it, across it) for the gust direction ψ_g
/// relative to the mean wind (docs/model.md §15.5): [g, 0] exactly when ψ_g = 0.
#[inline]
pub(crate) fn turned_gust(p: &Parameters, t: f64) -> [f64; 2] {
    let g = gust(p, t);
    if p.gust_direction == 0.0 {
        [g, 0.0]
    } else {
        let (s, c) = math::sin_cos(p.gust_direction);
        [g * c, g * s]
    }
}

/// The turbulence component a spectrum is asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TurbulenceComponent {
    /// u′, length scale L_u.
    Longitudinal,
    /// v′, the vertical shape with L_v = L_u (§14.8).
    Lateral,
    /// w′, L_w = L_u / 2.
    Vertical,
}

/// [`target_spectrum`] of any of the three components: the lateral one has the vertical
/// component's shape at the time scale L_v / V = L_u / V.
pub fn component_spectrum(
    spectrum: crate::params::TurbulenceSpectrum,
    component: TurbulenceComponent,
    sigma: f64,
    length_scale: f64,
    speed: f64,
    f: f64,
) -> f64 {
    match component {
        TurbulenceComponent::Longitudinal => {
            target_spectrum(spectrum, false, sigma, length_scale, speed, f)
        }
        TurbulenceComponent::Vertical => {
            target_spectrum(spectrum, true, sigma, length_scale, speed, f)
        }
        // the vertical shape with L_w = L_u/2 replaced by L_v = L_u
        TurbulenceComponent::Lateral => {
            target_spectrum(spectrum, true, sigma, 2.0 * length_scale, speed, f)
        }
    }
}

/// The target one-sided point spectrum of the turbulence (m²/s² per Hz) at frequency `f` (Hz):
/// the longitudinal (`vertical` false, length scale L_u) or vertical (L_w = L_u/2) component of
/// standard deviation `sigma`, convected at `speed` (docs/model.md §14.3, §14.6). Dryden's is its
/// filters' spectrum; von Kármán's is the exact spectrum the rational filters approximate.
pub fn target_spectrum(
    spectrum: crate::params::TurbulenceSpectrum,
    vertical: bool,
    sigma: f64,
    length_scale: f64,
    speed: f64,
    f: f64,
) -> f64 {
    use core::f64::consts::PI;
    let tau = if vertical { 0.5 } else { 1.0 } * length_scale / speed.abs();
    let x = 2.0 * PI * f * tau;
    let per_x = match spectrum {
        crate::params::TurbulenceSpectrum::Dryden if vertical => {
            (1.0 + 3.0 * x * x) / (PI * (1.0 + x * x) * (1.0 + x * x))
        }
        crate::params::TurbulenceSpectrum::Dryden => 2.0 / (PI * (1.0 + x * x)),
        crate::params::TurbulenceSpectrum::VonKarman => rational::von_karman_exact(vertical, x),
    };
    sigma * sigma * 2.0 * PI * tau * per_x
}

#[cfg(test)]
mod lateral_tests;
#[cfg(test)]
mod origin_tests;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod von_karman_tests;
