//! The tether model selected by the `tether_model` parameter, behind the one [`TetherSystem`] interface.

use super::galerkin::GalerkinSystem;
use super::lumped::LumpedSystem;
use super::motors::WithMotors;
use super::params::{
    validate_operating_point, Fix, IntegratorKind, OperatingPoint, ParamError, Parameters, Setting,
    TetherKind, UavDynamics,
};
use super::simulation::Simulation;
use super::spatial::SpatialSystem;
use super::validity;
use crate::numerics::{Bordered, Tridiagonal};
use crate::signals::Inputs;
use crate::system::{ModelError, Outputs, StaticSummary, TetherSystem};

/// Either tether model.
#[derive(Debug, Clone)]
pub enum AnyTether {
    /// The paper's Galerkin model.
    Galerkin(GalerkinSystem),
    /// The lumped-mass model with ground contact.
    Lumped(LumpedSystem),
    /// The rigid-body UAV on the 3-D lumped tether (`uav_dynamics` = rigid_body).
    Spatial(SpatialSystem),
    /// The Galerkin model with lagging motors (`motor_time_constant` > 0, docs/model.md §16.8).
    GalerkinMotors(WithMotors<GalerkinSystem>),
    /// The lumped-mass model with lagging motors.
    LumpedMotors(WithMotors<LumpedSystem>),
}

/// A planar model's refusal of a wind direction other than 0 (docs/model.md §17.1), naming
/// `uav_dynamics` = rigid_body and, for the Galerkin model, `tether_model` = lumped.
pub(crate) fn planar_wind_direction(
    params: &Parameters,
    wind_direction: f64,
) -> Result<(), ParamError> {
    if wind_direction == 0.0 {
        return Ok(());
    }
    let mut fixes = vec![Fix::set(Setting::equal("wind_direction", 0.0))];
    let mut rigid = vec![Setting::equal(
        "uav_dynamics",
        UavDynamics::RigidBody as i64 as f64,
    )];
    if params.tether_model == TetherKind::Galerkin {
        rigid.push(Setting::equal(
            "tether_model",
            TetherKind::Lumped as i64 as f64,
        ));
    }
    fixes.push(Fix::all(rigid));
    Err(ParamError::new(
        "wind_direction",
        wind_direction,
        "0 with uav_dynamics = point_mass: the paper's planar model takes the wind in its x-y \
         plane; a wind from another direction needs the rigid body on the 3-D lumped tether"
            .into(),
    )
    .with_fixes(fixes))
}

impl AnyTether {
    /// Validates the parameters and the operating point, computes the static equilibrium and builds
    /// the model that `params.tether_model` selects.
    pub fn new(params: &Parameters, op: &OperatingPoint) -> Result<Self, ModelError> {
        params.validate()?;
        validate_operating_point(op)?;
        crate::wind::validate_turbulence(params, op)?;
        let chain = params.tether_model == TetherKind::Lumped
            && params.uav_dynamics == UavDynamics::PointMass;
        if params.integrator == IntegratorKind::TrBdf2 && !chain {
            let others: Vec<String> = IntegratorKind::ALL
                .iter()
                .filter(|(kind, _, _)| *kind != IntegratorKind::TrBdf2)
                .map(|(kind, name, _)| format!("{} ({name})", kind.value()))
                .collect();
            return Err(ModelError::Parameter(
                ParamError::new(
                    "integrator",
                    params.integrator.value(),
                    format!(
                        "{} with the Galerkin model or the rigid body: trbdf2 needs the \
                         planar lumped chain's block-tridiagonal Jacobian",
                        others.join(", ")
                    ),
                )
                .with_fixes(vec![Fix::set(Setting::equal(
                    "integrator",
                    IntegratorKind::Automatic.value(),
                ))]),
            ));
        }
        if params.uav_dynamics == UavDynamics::PointMass {
            planar_wind_direction(params, op.wind_direction)?;
        }
        validity::check_motor_step(params)?;
        // the rigid body carries its own motors; a planar model takes them from the wrapper
        let motors = params.motor_time_constant > 0.0;
        let (system, strain_bound, name) = match params.tether_model {
            _ if params.uav_dynamics == UavDynamics::RigidBody => (
                AnyTether::Spatial(SpatialSystem::new(params, op)?),
                crate::lumped::MAX_STRAIN,
                "rigid-body lumped",
            ),
            TetherKind::Galerkin => {
                let planar = GalerkinSystem::new(params, op)?;
                let system = if motors {
                    AnyTether::GalerkinMotors(WithMotors::new(planar, op.rotor_speeds))
                } else {
                    AnyTether::Galerkin(planar)
                };
                (system, crate::galerkin::STRAIN_LIMIT, "Galerkin")
            }
            TetherKind::Lumped => {
                let planar = LumpedSystem::new(params, op)?;
                let system = if motors {
                    AnyTether::LumpedMotors(WithMotors::new(planar, op.rotor_speeds))
                } else {
                    AnyTether::Lumped(planar)
                };
                (system, crate::lumped::MAX_STRAIN, "lumped")
            }
        };
        validity::check_gust_resolution(params)?;
        // The validity domain of a step holds at the start too (docs/model.md §9.5): the strain
        // bound with its cause and a fix, then the model's own state check.
        validity::check_static_strain(
            params,
            op,
            system.statics().top_tension,
            strain_bound,
            name,
            &|| {
                // Only the Galerkin model has no ground: below the touch-down trim it is unphysical
                // (unless allowed), with no trim in range at any speed.
                (params.tether_model == TetherKind::Galerkin
                    && params.uav_dynamics != UavDynamics::RigidBody
                    && !params.allow_unphysical_statics)
                    .then(|| {
                        crate::statics::minimum_physical_rotor_speed(params, op)
                            .unwrap_or(f64::INFINITY)
                    })
            },
            &|w| {
                let mut at = *op;
                at.rotor_speeds = [w; 4];
                fn top<S: TetherSystem>(s: S) -> f64 {
                    s.statics().top_tension
                }
                // A lumped model refuses a slower rotor only where the UAV sinks to the ground:
                // no fix there (an infinite tension); the Galerkin model's refusal below its
                // touch-down trim is the fixes' order's business (`None`).
                match params.tether_model {
                    _ if params.uav_dynamics == UavDynamics::RigidBody => {
                        Some(SpatialSystem::new(params, &at).map_or(f64::INFINITY, top))
                    }
                    TetherKind::Galerkin => GalerkinSystem::new(params, &at).ok().map(top),
                    TetherKind::Lumped => {
                        Some(LumpedSystem::new(params, &at).map_or(f64::INFINITY, top))
                    }
                }
            },
        )?;
        let mut x0 = vec![0.0; system.state_len()];
        system.initial_state(&mut x0);
        system.check_state(0.0, &x0).map_err(|e| match e {
            ModelError::OutOfDomain { reason, .. } => {
                // The strain check above sees the UAV's load, the top tension; the cable's own
                // weight and drag add to it down the cable, and a strong tangential drag makes
                // the anchor's segment the most stretched: a stiffer cable is the fix there.
                let statics = system.statics();
                let end = statics.top_tension.max(statics.bottom_tension);
                let (cause, fixes) = if end > strain_bound * params.axial_stiffness() {
                    (
                        format!(
                            " (the tension at the anchor, {} N, and at the UAV, {} N, of the \
                             cable's weight and drag and the UAV's load: more than the {} % bound \
                             of EA = {} N)",
                            number_text::approx(statics.bottom_tension),
                            number_text::approx(statics.top_tension),
                            number_text::number(100.0 * strain_bound),
                            number_text::approx(params.axial_stiffness())
                        ),
                        validity::stiffer_cable(params, end, strain_bound, false)
                            .into_iter()
                            .collect(),
                    )
                } else {
                    (String::new(), Vec::new())
                };
                ModelError::Unphysical(crate::params::Refusal::new(
                    format!(
                        "the static state is outside the {name} model's validity domain: \
                         {reason}{cause}"
                    ),
                    fixes,
                ))
            }
            other => other,
        })?;
        Ok(system)
    }
}

macro_rules! delegate {
    ($self:ident, $m:ident => $e:expr) => {
        match $self {
            AnyTether::Galerkin($m) => $e,
            AnyTether::Lumped($m) => $e,
            AnyTether::Spatial($m) => $e,
            AnyTether::GalerkinMotors($m) => $e,
            AnyTether::LumpedMotors($m) => $e,
        }
    };
}

impl TetherSystem for AnyTether {
    fn set_time_origin(&mut self, t0: f64) {
        delegate!(self, m => m.set_time_origin(t0))
    }

    fn state_len(&self) -> usize {
        delegate!(self, m => m.state_len())
    }
    fn initial_state(&self, x: &mut [f64]) {
        delegate!(self, m => m.initial_state(x))
    }
    fn derivative(&mut self, t: f64, x: &[f64], u: &Inputs, dx: &mut [f64]) {
        delegate!(self, m => m.derivative(t, x, u, dx))
    }
    fn outputs(&mut self, t: f64, x: &[f64], u: &Inputs) -> Outputs {
        delegate!(self, m => m.outputs(t, x, u))
    }
    fn statics(&self) -> &StaticSummary {
        delegate!(self, m => m.statics())
    }
    fn parameters(&self) -> &Parameters {
        delegate!(self, m => m.parameters())
    }
    fn set_tunable(&mut self, p: &Parameters) {
        delegate!(self, m => m.set_tunable(p))
    }
    fn check_every_step(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
        delegate!(self, m => m.check_every_step(t, x))
    }
    fn check_state(&self, t: f64, x: &[f64]) -> Result<(), ModelError> {
        delegate!(self, m => m.check_state(t, x))
    }
    fn chain_nodes(&self) -> Option<usize> {
        delegate!(self, m => m.chain_nodes())
    }
    fn chain_motors(&self) -> usize {
        delegate!(self, m => m.chain_motors())
    }
    fn axial_force_error(&self, x: &[f64], err: &[f64], rtol: f64) -> Option<f64> {
        delegate!(self, m => m.axial_force_error(x, err, rtol))
    }
    fn explicit_stable_step(&self) -> Option<f64> {
        delegate!(self, m => m.explicit_stable_step())
    }
    fn bordered_chain(&self) -> Option<(usize, usize)> {
        delegate!(self, m => m.bordered_chain())
    }
    fn crossed_kink(&self, a: &[f64], b: &[f64]) -> bool {
        delegate!(self, m => m.crossed_kink(a, b))
    }
    fn chain_jacobian(
        &mut self,
        t: f64,
        x: &[f64],
        u: &Inputs,
        positions: &mut Tridiagonal,
        velocities: &mut Tridiagonal,
    ) -> bool {
        delegate!(self, m => m.chain_jacobian(t, x, u, positions, velocities))
    }
    fn bordered_jacobian(
        &mut self,
        t: f64,
        x: &[f64],
        u: &Inputs,
        positions: &mut Bordered,
        velocities: &mut Bordered,
    ) -> Option<u64> {
        delegate!(self, m => m.bordered_jacobian(t, x, u, positions, velocities))
    }
    fn cable_position(&self, x: &[f64], s: f64) -> [f64; 2] {
        delegate!(self, m => m.cable_position(x, s))
    }
    fn cable_displacement(&self, x: &[f64], s: f64) -> [f64; 2] {
        delegate!(self, m => m.cable_displacement(x, s))
    }
    fn cable_shape(&self, x: &[f64], points: usize) -> Vec<[f64; 2]> {
        delegate!(self, m => m.cable_shape(x, points))
    }
    fn cable_shape_3d(&self, x: &[f64], points: usize) -> Vec<[f64; 3]> {
        delegate!(self, m => m.cable_shape_3d(x, points))
    }
    fn project(&self, x: &mut [f64]) {
        delegate!(self, m => m.project(x))
    }
    fn check_restored(&self, x: &[f64]) -> Result<(), ModelError> {
        delegate!(self, m => m.check_restored(x))
    }
    fn rotor_loads(&mut self, t: f64, x: &[f64], u: &Inputs) -> [crate::rotor::RotorLoads; 4] {
        delegate!(self, m => m.rotor_loads(t, x, u))
    }
    fn check_inputs(&self, t: f64, u: &Inputs) -> Result<(), ModelError> {
        match self {
            AnyTether::Spatial(_) => Ok(()),
            AnyTether::Galerkin(_)
            | AnyTether::Lumped(_)
            | AnyTether::GalerkinMotors(_)
            | AnyTether::LumpedMotors(_) => {
                planar_wind_direction(self.parameters(), u.wind_direction).map_err(|e| {
                    ModelError::OutOfDomain {
                        time: t,
                        reason: e.to_string(),
                    }
                })
            }
        }
    }
}

/// The simulation the FMU and the command line run: the selected tether model under the selected
/// integrator.
pub type TetherSimulation = Simulation<AnyTether>;

/// Builds the selected model in its static equilibrium at `start_time`.
pub fn build_simulation(
    params: &Parameters,
    op: &OperatingPoint,
    start_time: f64,
) -> Result<TetherSimulation, ModelError> {
    validity::check_time_resolution(start_time, params.solver_step)?;
    Ok(Simulation::new(AnyTether::new(params, op)?, start_time))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::outputs::output_array;
    use crate::PARAMETERS;

    /// A soft cable (1e7 Pa) with a tangential drag coefficient of 10 in the suspended case: the
    /// UAV's load leaves the top within the strain bound, but the drag down the cable stretches
    /// the anchor's segment 55 %. The refusal names the modulus that carries the anchor's tension
    /// at half the bound, and at that modulus the static anchor strain is about 25 % (20–30 %: the
    /// stiffer cable's shape moves the tension a little) and the model builds.
    #[test]
    fn a_cable_stretched_at_the_anchor_by_its_own_drag_gets_a_stiffer_cable() {
        let (p, op) = crate::params::Preset::Suspended.build();
        let soft = Parameters {
            cable_tangential_drag_coefficient: 10.0,
            cable_elastic_modulus: 1e7,
            ..p
        };
        let ModelError::Unphysical(refusal) = AnyTether::new(&soft, &op).unwrap_err() else {
            panic!("not an unphysical static state")
        };
        assert!(
            refusal.reason.contains("segment 1 is stretched"),
            "{refusal}"
        );
        let [fix] = &refusal.fixes[..] else {
            panic!("one fix expected: {refusal}")
        };
        let mut stiff = soft.clone();
        fix.apply(&mut stiff, &mut op.clone()).unwrap();
        assert!(stiff.cable_elastic_modulus > 2e7, "{refusal}");
        let system = AnyTether::new(&stiff, &op).unwrap();
        let strain = system.statics().bottom_tension / stiff.axial_stiffness();
        assert!(
            (0.2..0.3).contains(&strain),
            "anchor strain {strain} after {refusal}"
        );
    }

    /// TR-BDF2 on the Galerkin model is refused naming `integrator` and the values that do run
    /// there; each of them (`5 (bdf2)` among them) then builds and steps.
    #[test]
    fn trbdf2_on_the_galerkin_model_is_refused_and_every_named_integrator_runs() {
        let (mut p, op) = crate::Preset::Suspended.build();
        p.tether_model = TetherKind::Galerkin;
        p.integrator = IntegratorKind::TrBdf2;
        let err = build_simulation(&p, &op, 0.0)
            .map(|_| ())
            .expect_err("refused")
            .to_string();
        assert!(err.contains("integrator"), "{err}");
        for (named, kind) in [
            ("0 (automatic)", IntegratorKind::Automatic),
            ("1 (rk4)", IntegratorKind::Rk4),
            ("2 (dopri5)", IntegratorKind::Dopri5),
            ("4 (esdirk)", IntegratorKind::Esdirk),
            ("5 (bdf2)", IntegratorKind::Bdf2),
        ] {
            assert!(err.contains(named), "{named}: {err}");
            p.integrator = kind;
            let mut sim = build_simulation(&p, &op, 0.0).unwrap();
            let inputs = crate::InputSignal::constant(Inputs {
                wind_speed: op.wind_speed,
                rotor_speeds: op.rotor_speeds,
                ..Default::default()
            });
            sim.advance(1.0, &inputs).unwrap();
        }
    }

    /// Every parameter the table flags tunable reaches the running model: after `set_tunable` the
    /// model reports the new value and computes differently with it, in both tether models.
    #[test]
    fn every_tunable_parameter_is_applied() {
        let op = OperatingPoint {
            wind_speed: 5.0,
            rotor_speeds: [555.0; 4],
            wind_direction: 0.0,
        };
        let u = Inputs {
            wind_speed: op.wind_speed,
            rotor_speeds: op.rotor_speeds,
            ..Default::default()
        };
        let times: Vec<f64> = (0..30).map(|k| 0.5 + k as f64).collect();
        let models = [
            (TetherKind::Lumped, UavDynamics::PointMass),
            (TetherKind::Galerkin, UavDynamics::PointMass),
            (TetherKind::Lumped, UavDynamics::RigidBody),
        ];
        for (tether_model, uav_dynamics) in models {
            let p = Parameters {
                tether_model,
                uav_dynamics,
                ..Parameters::default()
            };
            let built = AnyTether::new(&p, &op).unwrap();
            let mut x = vec![0.0; built.state_len()];
            built.initial_state(&mut x);
            let behaviour = |model: &mut AnyTether| -> Vec<u64> {
                let mut dx = vec![0.0; x.len()];
                let mut bits = Vec::new();
                for &t in &times {
                    model.derivative(t, &x, &u, &mut dx);
                    bits.extend(dx.iter().map(|v| v.to_bits()));
                    bits.extend(output_array(&model.outputs(t, &x, &u)).map(f64::to_bits));
                }
                bits
            };
            let before = behaviour(&mut built.clone());
            for spec in PARAMETERS.iter().filter(|s| s.tunable) {
                if spec.name == "gust_direction" && uav_dynamics == UavDynamics::PointMass {
                    // the planar models refuse a turned gust (docs/model.md §15.5)
                    assert!(Parameters {
                        gust_direction: spec.another_valid_value(&p),
                        ..p.clone()
                    }
                    .validate_gust_direction()
                    .is_err());
                    continue;
                }
                let mut changed = p.clone();
                spec.apply(&mut changed, spec.another_valid_value(&p))
                    .unwrap();
                let mut model = built.clone();
                model.set_tunable(&changed);
                assert_eq!(
                    model.parameters(),
                    &changed,
                    "{tether_model:?}: {} not taken over",
                    spec.name
                );
                assert_ne!(
                    behaviour(&mut model),
                    before,
                    "{tether_model:?}: {} changed but the model computes as before",
                    spec.name
                );
            }
        }
    }

    /// `set_tunable` leaves the parameters that are not tunable as the model was built with.
    #[test]
    fn set_tunable_ignores_fixed_parameters() {
        for tether_model in [TetherKind::Lumped, TetherKind::Galerkin] {
            let (mut p, op) = crate::Preset::PaperTunnel.build();
            p.tether_model = tether_model;
            let mut model = AnyTether::new(&p, &op).unwrap();
            for spec in PARAMETERS.iter().filter(|s| !s.tunable) {
                let mut changed = p.clone();
                spec.apply(&mut changed, spec.another_valid_value(&p))
                    .unwrap();
                model.set_tunable(&changed);
                assert_eq!(model.parameters(), &p, "{tether_model:?}: {}", spec.name);
            }
        }
    }
}
