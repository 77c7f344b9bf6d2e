//! A tiny closed-loop test world (not a simulator: rectangular rooms only) that turns the
//! agent's Actions into hand-computed Measures: CiberRato's motor filter and kinematics without
//! noise, IR as 1/d to the room's boundary along the sensor's three cone rays (rounded to 0.1),
//! the compass rounded to whole degrees, a disc target for the ground sensor.
#![allow(dead_code)]

use rato_types::{Actions, Buttons, Measures, Point};

/// A room: the free rectangle [x0, x1] × [y0, y1] (wall faces), robot start at the origin.
pub struct World {
    pub x0: f64,
    pub x1: f64,
    pub y0: f64,
    pub y1: f64,
    pub x: f64,
    pub y: f64,
    pub heading: f64,
    out: (f64, f64),
    cmd: (f64, f64),
    pub target: Option<(Point, f64)>,
    pub time: u32,
    pub collisions: u32,
    pub ir_angles_deg: [f64; 4],
}

impl World {
    pub fn room(x0: f64, x1: f64, y0: f64, y1: f64) -> Self {
        Self {
            x0,
            x1,
            y0,
            y1,
            x: 0.0,
            y: 0.0,
            heading: 0.0,
            out: (0.0, 0.0),
            cmd: (0.0, 0.0),
            target: None,
            time: 0,
            collisions: 0,
            ir_angles_deg: [60.0, 0.0, -60.0, 180.0],
        }
    }

    fn ray(&self, px: f64, py: f64, a: f64) -> f64 {
        let (c, s) = (a.cos(), a.sin());
        let mut d = f64::INFINITY;
        if c > 1e-9 {
            d = d.min((self.x1 - px) / c);
        }
        if c < -1e-9 {
            d = d.min((self.x0 - px) / c);
        }
        if s > 1e-9 {
            d = d.min((self.y1 - py) / s);
        }
        if s < -1e-9 {
            d = d.min((self.y0 - py) / s);
        }
        d.max(0.0)
    }

    /// The measures of the current cycle.
    pub fn measures(&self) -> Measures {
        let mut ir = [None; 4];
        for (i, deg) in self.ir_angles_deg.iter().enumerate() {
            let a = self.heading + deg.to_radians();
            let (px, py) = (self.x + 0.5 * a.cos(), self.y + 0.5 * a.sin());
            let d = [-30.0f64, 0.0, 30.0]
                .iter()
                .map(|o| self.ray(px, py, a + o.to_radians()))
                .fold(f64::INFINITY, f64::min);
            let v = if d > 0.01 { 1.0 / d } else { 100.0 };
            ir[i] = Some((10.0 * v + 0.5).floor() / 10.0);
        }
        let ground = match self.target {
            Some((c, r)) if Point::new(self.x, self.y).distance(c) <= r - 0.5 => 0,
            _ => -1,
        };
        Measures {
            time: self.time,
            collision: Some(false),
            compass: Some((self.heading.to_degrees() + 0.5).floor()),
            ground: Some(ground),
            ir,
            buttons: Buttons {
                start: true,
                stop: false,
            },
            ..Measures::default()
        }
    }

    /// Applies `a` for one cycle and returns the new measures.
    pub fn step(&mut self, a: &Actions) -> Measures {
        if let Some(l) = a.left_motor {
            self.cmd.0 = l.clamp(-0.15, 0.15);
        }
        if let Some(r) = a.right_motor {
            self.cmd.1 = r.clamp(-0.15, 0.15);
        }
        self.time += 1;
        self.out = (
            0.5 * self.cmd.0 + 0.5 * self.out.0,
            0.5 * self.cmd.1 + 0.5 * self.out.1,
        );
        let v = (self.out.0 + self.out.1) / 2.0;
        let (nx, ny) = (
            self.x + v * self.heading.cos(),
            self.y + v * self.heading.sin(),
        );
        let hit =
            nx - self.x0 < 0.5 || self.x1 - nx < 0.5 || ny - self.y0 < 0.5 || self.y1 - ny < 0.5;
        if !hit {
            self.x = nx;
            self.y = ny;
        }
        self.heading += self.out.1 - self.out.0;
        if self.heading > std::f64::consts::PI {
            self.heading -= 2.0 * std::f64::consts::PI;
        } else if self.heading <= -std::f64::consts::PI {
            self.heading += 2.0 * std::f64::consts::PI;
        }
        let mut m = self.measures();
        m.collision = Some(hit);
        if hit {
            self.collisions += 1;
        }
        m
    }
}
