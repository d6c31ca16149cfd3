//! The wind in three dimensions (docs/model.md §17.1): the planar [`WindField`]'s along-wind
//! component (the mean wind times the shear, the gust and u′) along the mean wind's direction
//! (cos ψ_w, 0, sin ψ_w), the vertical component (the vertical input and w′) along y, and the
//! lateral turbulence v′ (docs/model.md §14.8) along (−sin ψ_w, 0, cos ψ_w); a gust turned by
//! `gust_direction` ψ_g splits into both (docs/model.md §15.5).

use crate::numerics::math;
use crate::params::Parameters;
use crate::signals::Inputs;
use crate::wind::{turned_gust, WindField};

/// The wind vector (world) of the components `w` = [along, vertical, lateral] in direction `psi`.
#[inline]
pub(crate) fn wind_vector(w: [f64; 3], psi: f64) -> [f64; 3] {
    // the wind along x, the default, is asked for at every evaluation: sin ±0 = ±0 and cos 0 = 1
    // exactly, the functions' own values, without the calls
    let (s, c) = if psi == 0.0 {
        (psi, 1.0)
    } else {
        math::sin_cos(psi)
    };
    let [along, vertical, lateral] = w;
    [along * c - lateral * s, vertical, along * s + lateral * c]
}

/// The along-wind, vertical and lateral components at height `height` at time `t` (`with_gust`
/// false: the mean field of the statics); the first two as the planar lumped model computes them.
pub(crate) fn components(
    field: &mut WindField,
    p: &Parameters,
    u: &Inputs,
    t: f64,
    height: f64,
    with_gust: bool,
) -> [f64; 3] {
    if field.is_uniform() {
        let [g, lateral] = if with_gust {
            turned_gust(p, t)
        } else {
            [0.0, 0.0]
        };
        return [u.wind_speed + g, u.vertical_wind_speed, lateral];
    }
    if with_gust {
        let w = field.components_at(p, u, t, height);
        [w.along, w.vertical, w.lateral]
    } else {
        let [along, vertical] = field.mean_at(u, height);
        [along, vertical, 0.0]
    }
}
