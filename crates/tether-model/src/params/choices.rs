//! The model choices that are selectors, each with the items the FMU and the command line
//! name (in value order) and the conversion from its number.

/// Which tether model integrates the cable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TetherKind {
    /// Lumped-mass segments with ground contact (default; right in every regime).
    Lumped = 1,
    /// The paper's Galerkin model (sin(βs/l) modes, eqs 17–25); no ground, no slack.
    Galerkin = 2,
}

/// The cable normal-drag law (docs/model.md §2.3, §10.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CableDragLaw {
    /// Eq (7) as printed: w = −V sin θ − u̇2 with the deformed angle θ, force along the reference e2.
    Paper = 1,
    /// Eq (7) with the reference angle θ0 instead of θ.
    Reference = 2,
    /// Morison drag normal to the deformed cable, relative velocity projected on the deformed normal.
    Exact = 3,
}

/// How the UAV moves (docs/vehicle-interface.md "The UAV's modes", docs/model.md §15).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UavDynamics {
    /// The paper's point mass with the trim attitude fixed, in the vertical x–y plane (default).
    PointMass = 1,
    /// A rigid body with 6 degrees of freedom on the three-dimensional lumped tether.
    RigidBody = 2,
}

/// How the UAV drag velocity is projected (docs/model.md §2.2, §10.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UavDragProjection {
    /// V_D = (V − v_x) cos φ + v_y sin φ: the body axis n_D = (cos φ, −sin φ) of eqs (12)–(13).
    Consistent = 1,
    /// Eq (15) as printed: V_D = (V − v_x) cos φ − v_y sin φ.
    Paper = 2,
}

/// How the tether's equations of motion are integrated in time (docs/model.md §7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IntegratorKind {
    /// The model's own choice (docs/model.md §7.7): [`IntegratorKind::Esdirk`] for the Galerkin
    /// model, [`IntegratorKind::Bdf2`] for the lumped one.
    Automatic = 0,
    /// Classical RK4 at the fixed step `solver_step` (docs/model.md §7.1), refused beyond its
    /// stability limit (§7.2).
    Rk4 = 1,
    /// Dormand–Prince 5(4), explicit, step chosen by the error estimate (docs/model.md §7.5).
    Dopri5 = 2,
    /// TR-BDF2, implicit and L-stable, Newton on the block-tridiagonal Jacobian of the lumped chain
    /// (docs/model.md §7.6); the lumped model only.
    TrBdf2 = 3,
    /// ESDIRK4(3)6L[2]SA, implicit, L-stable, fourth order, Newton on the chain's block-tridiagonal
    /// Jacobian (lumped) or a dense one (Galerkin) (docs/model.md §7.11).
    Esdirk = 4,
    /// Variable-step BDF2, implicit, L-stable, one Newton solve per step on the same Jacobians as
    /// TR-BDF2, which starts it (docs/model.md §7.13).
    Bdf2 = 5,
}

impl IntegratorKind {
    /// Every integrator in value order (value = position), with its name for the FMU and the
    /// command line and a description: the one table of the integrators' names and numbers.
    pub const ALL: [(IntegratorKind, &'static str, &'static str); 6] = [
        (
            IntegratorKind::Automatic,
            "automatic",
            "esdirk for the Galerkin model, bdf2 for the lumped one (esdirk under turbulence), with the accuracy contract: the axial forces in the error test, RK4 steps for communication steps within RK4's stable step",
        ),
        (
            IntegratorKind::Rk4,
            "rk4",
            "classical RK4 at the fixed step solver_step",
        ),
        (
            IntegratorKind::Dopri5,
            "dopri5",
            "Dormand-Prince 5(4), explicit, adaptive step",
        ),
        (
            IntegratorKind::TrBdf2,
            "trbdf2",
            "TR-BDF2, implicit, adaptive step (lumped model only)",
        ),
        (
            IntegratorKind::Esdirk,
            "esdirk",
            "ESDIRK4(3)6L[2]SA, implicit, fourth order, adaptive step",
        ),
        (
            IntegratorKind::Bdf2,
            "bdf2",
            "variable-step BDF2, implicit, one stage per step, adaptive step",
        ),
    ];

    /// The value of the `integrator` parameter.
    pub fn value(self) -> f64 {
        self as i64 as f64
    }

    /// The integrator of a value of the `integrator` parameter.
    pub fn from_value(v: f64) -> Option<IntegratorKind> {
        IntegratorKind::ALL
            .iter()
            .find(|(kind, _, _)| kind.value() == v)
            .map(|(kind, _, _)| *kind)
    }

    /// The name of the integrator (`rk4`).
    pub fn name(self) -> &'static str {
        IntegratorKind::ALL
            .iter()
            .find(|(kind, _, _)| *kind == self)
            .map_or("?", |(_, name, _)| *name)
    }
}

/// How each rotor's thrust and torque are computed (docs/model.md §16).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RotorModel {
    /// The paper's eq (16): the induced velocity frozen at its hover value v_h (default, bit for
    /// bit the model before issue 26).
    MomentumEq16 = 1,
    /// Blade-element momentum theory with the air velocity through each disc (docs/model.md §16).
    BladeElement = 2,
}

/// Shape of the gust in time (docs/model.md §2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GustMode {
    /// One 1 − cos pulse of duration T starting at `gust_start` (default).
    Single = 1,
    /// The 1 − cos pulse repeated with period T from `gust_start` on.
    Periodic = 2,
}

/// The law of the mean wind over the height (docs/model.md §14.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindProfile {
    /// Power law V̄(z) = V̄_ref (z / z_ref)^α (default; α = 0 is the paper's uniform wind).
    Power = 1,
    /// Log law V̄(z) = V̄_ref ln(z / z0) / ln(z_ref / z0).
    Log = 2,
}

/// The spectrum of the turbulence (docs/model.md §14.3, §14.6).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TurbulenceSpectrum {
    /// Dryden's exact rational spectra (default).
    Dryden = 1,
    /// Von Kármán's spectra through MIL-HDBK-1797's rational approximations (second-order
    /// longitudinal, third-order vertical filters).
    VonKarman = 2,
}

pub(super) const TETHER_ITEMS: &[(&str, &str)] = &[
    ("lumped", "lumped-mass segments with ground contact"),
    (
        "galerkin",
        "the paper's Galerkin model (no ground, no slack)",
    ),
];
pub(super) const DRAG_LAW_ITEMS: &[(&str, &str)] = &[
    ("paper", "eq (7) as printed: deformed angle, force along e2"),
    ("reference", "eq (7) with the reference angle theta0"),
    ("exact", "Morison drag normal to the deformed cable"),
];
pub(super) const UAV_DYNAMICS_ITEMS: &[(&str, &str)] = &[
    (
        "point_mass",
        "the paper's point mass, fixed trim attitude, planar",
    ),
    (
        "rigid_body",
        "6-degree-of-freedom rigid body on the 3-D lumped tether",
    ),
];
pub(super) const PROJECTION_ITEMS: &[(&str, &str)] = &[
    ("consistent", "body axis of eqs (12)-(13)"),
    ("paper", "eq (15) as printed"),
];
/// The integrators' names for the FMU and the command line, in value order: derived from
/// [`IntegratorKind::ALL`].
pub(super) const INTEGRATOR_ITEMS: &[(&str, &str)] = &{
    let mut items = [("", ""); IntegratorKind::ALL.len()];
    let mut i = 0;
    while i < items.len() {
        let (_, name, description) = IntegratorKind::ALL[i];
        items[i] = (name, description);
        i += 1;
    }
    items
};
pub(super) const ROTOR_MODEL_ITEMS: &[(&str, &str)] = &[
    (
        "momentum_eq16",
        "the paper's eq (16), induced velocity frozen at hover",
    ),
    (
        "blade_element",
        "blade-element momentum theory in the air through each disc (docs/model.md section 16)",
    ),
];
pub(super) const GUST_ITEMS: &[(&str, &str)] = &[
    ("single", "one 1-cos pulse"),
    ("periodic", "the pulse repeated with period T"),
];

pub(super) const WIND_PROFILE_ITEMS: &[(&str, &str)] = &[
    ("power", "power law (z/z_ref)^alpha"),
    ("log", "log law ln(z/z0)/ln(z_ref/z0)"),
];

pub(super) const TURBULENCE_SPECTRUM_ITEMS: &[(&str, &str)] = &[
    ("dryden", "Dryden, exact rational filters"),
    (
        "von_karman",
        "von Karman, MIL-HDBK-1797 rational approximations (docs/model.md section 14.6)",
    ),
];

pub(super) fn turbulence_spectrum_from(v: f64) -> TurbulenceSpectrum {
    if v == 2.0 {
        TurbulenceSpectrum::VonKarman
    } else {
        TurbulenceSpectrum::Dryden
    }
}

pub(super) fn wind_profile_from(v: f64) -> WindProfile {
    if v == 2.0 {
        WindProfile::Log
    } else {
        WindProfile::Power
    }
}

pub(super) fn tether_from(v: f64) -> TetherKind {
    if v == 2.0 {
        TetherKind::Galerkin
    } else {
        TetherKind::Lumped
    }
}
pub(super) fn drag_law_from(v: f64) -> CableDragLaw {
    match v as i64 {
        2 => CableDragLaw::Reference,
        3 => CableDragLaw::Exact,
        _ => CableDragLaw::Paper,
    }
}
pub(super) fn projection_from(v: f64) -> UavDragProjection {
    if v == 2.0 {
        UavDragProjection::Paper
    } else {
        UavDragProjection::Consistent
    }
}
pub(super) fn integrator_from(v: f64) -> IntegratorKind {
    IntegratorKind::from_value(v).unwrap_or(IntegratorKind::Automatic)
}
pub(super) fn rotor_model_from(v: f64) -> RotorModel {
    if v == 2.0 {
        RotorModel::BladeElement
    } else {
        RotorModel::MomentumEq16
    }
}
pub(super) fn gust_from(v: f64) -> GustMode {
    if v == 2.0 {
        GustMode::Periodic
    } else {
        GustMode::Single
    }
}
pub(super) fn uav_dynamics_from(v: f64) -> UavDynamics {
    if v == 2.0 {
        UavDynamics::RigidBody
    } else {
        UavDynamics::PointMass
    }
}
