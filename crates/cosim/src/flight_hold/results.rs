//! The results of a position-hold run and the measures docs/flight-control.md reports: the
//! largest horizontal and vertical deviation, when each settles, how long a rotor stays at a
//! limit.

/// One row of results, at a communication point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightRow {
    /// t_k (s).
    pub time: f64,
    /// `uav_x`, `uav_y`, `uav_z` (m, world).
    pub position: [f64; 3],
    /// The controller's `rotor_speed_1..4` in force (rad/s).
    pub rotor_speeds: [f64; 4],
    /// The controller's `saturated`.
    pub saturated: bool,
    /// The UAV's `top_tension` (N), after the exchange.
    pub top_tension: f64,
}

/// The result of a run.
#[derive(Debug, Clone)]
pub struct FlightRun {
    /// The position setpoint: the static `uav_x/y/z` (m).
    pub setpoint: [f64; 3],
    /// The static cable force on the UAV, `top_tension_x/y/z` (N, world).
    pub static_pull: [f64; 3],
    /// The controller's `rotor_speed_min`, `rotor_speed_max` (rad/s).
    pub rotor_limits: [f64; 2],
    /// The communication step (s).
    pub step: f64,
    /// One row per communication point.
    pub rows: Vec<FlightRow>,
}

impl FlightRun {
    /// The horizontal (x–z) and the vertical (y) deviation from the setpoint at each row (m).
    pub fn deviations(&self) -> impl Iterator<Item = (f64, f64, f64)> + '_ {
        let s = self.setpoint;
        self.rows.iter().map(move |r| {
            let (dx, dy, dz) = (
                r.position[0] - s[0],
                r.position[1] - s[1],
                r.position[2] - s[2],
            );
            (r.time, dx.hypot(dz), dy.abs())
        })
    }

    /// The largest horizontal deviation and its time.
    pub fn max_horizontal(&self) -> (f64, f64) {
        self.deviations()
            .map(|(t, h, _)| (h, t))
            .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
    }

    /// The largest vertical deviation and its time.
    pub fn max_vertical(&self) -> (f64, f64) {
        self.deviations()
            .map(|(t, _, v)| (v, t))
            .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
    }

    /// The largest horizontal and vertical deviations over `from <= t <= to` (m).
    pub fn max_between(&self, from: f64, to: f64) -> (f64, f64) {
        self.deviations()
            .filter(|(t, _, _)| (from..=to).contains(t))
            .fold((0.0, 0.0), |(h0, v0), (_, h, v)| (h0.max(h), v0.max(v)))
    }

    /// The first time from which the horizontal deviation stays below `horizontal` and the
    /// vertical below `vertical` (m); `None` if they do not at the last row.
    pub fn settled_within(&self, horizontal: f64, vertical: f64) -> Option<f64> {
        let rows: Vec<(f64, f64, f64)> = self.deviations().collect();
        match rows
            .iter()
            .rposition(|&(_, h, v)| h >= horizontal || v >= vertical)
        {
            None => Some(rows[0].0),
            Some(last) => rows.get(last + 1).map(|r| r.0),
        }
    }

    /// The longest stretch (s) over which some rotor speed stays at `rotor_speed_min` or
    /// `rotor_speed_max` (within 1e-9 of it), and the total time any is.
    pub fn rotor_saturation(&self) -> (f64, f64) {
        let [lo, hi] = self.rotor_limits;
        let at_limit = |r: &FlightRow| {
            r.rotor_speeds
                .iter()
                .any(|&w| w <= lo + 1e-9 || w >= hi - 1e-9)
        };
        let (mut longest, mut run, mut total) = (0usize, 0usize, 0usize);
        for r in &self.rows {
            if at_limit(r) {
                run += 1;
                total += 1;
                longest = longest.max(run);
            } else {
                run = 0;
            }
        }
        (longest as f64 * self.step, total as f64 * self.step)
    }

    /// The lowest and highest rotor speed commanded over the run (rad/s).
    pub fn rotor_speed_range(&self) -> (f64, f64) {
        self.rows
            .iter()
            .flat_map(|r| r.rotor_speeds)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), w| {
                (lo.min(w), hi.max(w))
            })
    }

    /// The total time the controller reports `saturated` (a rotor limit cut the wrench) (s).
    pub fn saturated_time(&self) -> f64 {
        self.rows.iter().filter(|r| r.saturated).count() as f64 * self.step
    }

    /// The rows as CSV.
    pub fn csv(&self) -> String {
        let mut out = String::from(
            "time,uav_x,uav_y,uav_z,rotor_speed_1,rotor_speed_2,rotor_speed_3,rotor_speed_4,saturated,top_tension\n",
        );
        for r in &self.rows {
            let [x, y, z] = r.position;
            let [a, b, c, d] = r.rotor_speeds;
            out += &format!(
                "{},{x},{y},{z},{a},{b},{c},{d},{},{}\n",
                r.time,
                u8::from(r.saturated),
                r.top_tension
            );
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(positions: &[[f64; 3]], speeds: &[f64]) -> FlightRun {
        FlightRun {
            setpoint: [0.0; 3],
            static_pull: [0.0; 3],
            rotor_limits: [100.0, 1000.0],
            step: 0.5,
            rows: positions
                .iter()
                .zip(speeds)
                .enumerate()
                .map(|(k, (p, &w))| FlightRow {
                    time: k as f64 * 0.5,
                    position: *p,
                    rotor_speeds: [w, 500.0, 500.0, 500.0],
                    saturated: false,
                    top_tension: 0.0,
                })
                .collect(),
        }
    }

    #[test]
    fn the_measures_read_what_they_say() {
        let r = run(
            &[
                [0.0; 3],
                [3.0, 0.5, 4.0],
                [0.1, -2.0, 0.0],
                [0.0, 0.05, 0.01],
                [0.0; 3],
            ],
            &[500.0, 1000.0, 1000.0, 100.0, 500.0],
        );
        assert_eq!(r.max_horizontal(), (5.0, 0.5));
        assert_eq!(r.max_vertical(), (2.0, 1.0));
        assert_eq!(r.settled_within(0.2, 0.1), Some(1.5));
        assert_eq!(r.settled_within(0.2, 0.01), Some(2.0));
        assert_eq!(r.rotor_saturation(), (1.5, 1.5));
        assert_eq!(r.max_between(1.0, 2.0), (0.1, 2.0));
    }
}
