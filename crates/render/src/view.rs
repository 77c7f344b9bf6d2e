//! The one place where lab coordinates (origin bottom-left, y north) become screen coordinates
//! (origin top-left, y down) and clip space. The lab is fitted into the canvas with its aspect
//! ratio kept and a small margin, centred.

use rato_types::Point;

/// A canvas size in device pixels and its device-pixel ratio (CSS px × ratio = device px).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viewport {
    /// Width in device pixels (at least 1).
    pub width: u32,
    /// Height in device pixels (at least 1).
    pub height: u32,
    /// Device pixels per CSS pixel (`window.devicePixelRatio`; 1 on a plain screen).
    pub pixel_ratio: f64,
    /// Magnification over the fitted view (1 = the whole lab; at most [`MAX_ZOOM`]).
    pub zoom: f64,
    /// The lab point (units) shown at the viewport's centre when zoomed in; `None` = the lab's
    /// centre.
    pub center: Option<(f64, f64)>,
}

/// The largest magnification a viewport accepts.
pub const MAX_ZOOM: f64 = 16.0;

impl Viewport {
    /// A viewport of `width` × `height` device pixels at `pixel_ratio` (both clamped sane).
    pub fn new(width: u32, height: u32, pixel_ratio: f64) -> Self {
        let pixel_ratio = if pixel_ratio.is_finite() && pixel_ratio > 0.0 {
            pixel_ratio
        } else {
            1.0
        };
        Self {
            width: width.max(1),
            height: height.max(1),
            pixel_ratio,
            zoom: 1.0,
            center: None,
        }
    }

    /// The same viewport magnified `zoom` times (clamped to 1..=[`MAX_ZOOM`]) around lab point
    /// `center` (non-finite coordinates mean the lab's centre).
    pub fn zoomed(self, zoom: f64, center: (f64, f64)) -> Self {
        let zoom = if zoom.is_finite() {
            zoom.clamp(1.0, MAX_ZOOM)
        } else {
            1.0
        };
        let center = (center.0.is_finite() && center.1.is_finite()).then_some(center);
        Self {
            zoom,
            center,
            ..self
        }
    }
}

/// The lab → screen transform for one viewport: uniform scale (aspect kept), lab centred.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LabView {
    /// The viewport.
    pub viewport: Viewport,
    /// Device pixels per lab unit.
    pub scale: f64,
    /// Device-pixel x of the lab's left edge.
    pub left: f64,
    /// Device-pixel y of the lab's top edge (its north side).
    pub top: f64,
    /// Lab height in units (needed to flip y).
    pub lab_height: f64,
}

/// Margin around the lab, in CSS pixels.
pub const MARGIN_CSS_PX: f64 = 8.0;

impl LabView {
    /// Fits a `lab_width` × `lab_height` lab into `viewport`. Degenerate labs count as 1 × 1.
    pub fn fit(viewport: Viewport, lab_width: f64, lab_height: f64) -> Self {
        let lw = if lab_width.is_finite() && lab_width > 0.0 {
            lab_width
        } else {
            1.0
        };
        let lh = if lab_height.is_finite() && lab_height > 0.0 {
            lab_height
        } else {
            1.0
        };
        let (vw, vh) = (f64::from(viewport.width), f64::from(viewport.height));
        let margin = (MARGIN_CSS_PX * viewport.pixel_ratio).min(vw.min(vh) * 0.1);
        let scale = ((vw - 2.0 * margin) / lw)
            .min((vh - 2.0 * margin) / lh)
            .max(1e-6)
            * viewport.zoom.clamp(1.0, MAX_ZOOM);
        // Each axis: centred when the lab fits, else the centre point in the middle with the
        // lab's edges kept within the margin of the viewport's.
        let place = |view: f64, len: f64, centre: f64| {
            if len * scale <= view - 2.0 * margin {
                (view - len * scale) / 2.0
            } else {
                (view / 2.0 - centre * scale).clamp(view - margin - len * scale, margin)
            }
        };
        let (cx, cy) = viewport.center.map_or((lw / 2.0, lh / 2.0), |(x, y)| {
            (x.clamp(0.0, lw), y.clamp(0.0, lh))
        });
        let left = place(vw, lw, cx);
        let top = place(vh, lh, lh - cy);
        Self {
            viewport,
            scale,
            left,
            top,
            lab_height: lh,
        }
    }

    /// Device-pixel position (x right, y down) of a lab point.
    pub fn to_pixels(&self, p: Point) -> (f64, f64) {
        (
            self.left + p.x * self.scale,
            self.top + (self.lab_height - p.y) * self.scale,
        )
    }

    /// CSS-pixel position of a lab point, relative to the canvas' top-left corner.
    pub fn to_css(&self, p: Point) -> (f64, f64) {
        let (x, y) = self.to_pixels(p);
        (x / self.viewport.pixel_ratio, y / self.viewport.pixel_ratio)
    }

    /// The lab point under a CSS-pixel position (inverse of [`LabView::to_css`]; for editors).
    pub fn from_css(&self, x: f64, y: f64) -> Point {
        self.from_pixels(x * self.viewport.pixel_ratio, y * self.viewport.pixel_ratio)
    }

    /// The lab point under a device-pixel position (inverse of [`LabView::to_pixels`]).
    pub fn from_pixels(&self, px: f64, py: f64) -> Point {
        Point::new(
            (px - self.left) / self.scale,
            self.lab_height - (py - self.top) / self.scale,
        )
    }

    /// Clip-space position (−1..1, y up) of a lab point.
    pub fn to_clip(&self, p: Point) -> [f32; 2] {
        let (x, y) = self.to_pixels(p);
        let (vw, vh) = (
            f64::from(self.viewport.width),
            f64::from(self.viewport.height),
        );
        [(x / vw * 2.0 - 1.0) as f32, (1.0 - y / vh * 2.0) as f32]
    }

    /// Lab units spanned by `css_px` CSS pixels (for line widths that stay crisp on any DPI).
    pub fn units_for_css_px(&self, css_px: f64) -> f64 {
        css_px * self.viewport.pixel_ratio / self.scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_aspect_and_centres() {
        // A 28 x 14 lab in a square canvas: width-limited, centred vertically.
        let v = LabView::fit(Viewport::new(600, 600, 1.0), 28.0, 14.0);
        assert!((v.scale - (600.0 - 16.0) / 28.0).abs() < 1e-9);
        let (x0, y0) = v.to_pixels(Point::new(0.0, 14.0));
        let (x1, y1) = v.to_pixels(Point::new(28.0, 0.0));
        assert!((x0 - 8.0).abs() < 1e-9 && (600.0 - x1 - 8.0).abs() < 1e-9);
        assert!(
            ((y1 - y0) / (x1 - x0) - 0.5).abs() < 1e-12,
            "aspect 2:1 kept"
        );
        assert!((y0 - (600.0 - y1)).abs() < 1e-9, "centred vertically");
    }

    #[test]
    fn high_dpi_doubles_device_pixels_not_css_pixels() {
        let v1 = LabView::fit(Viewport::new(400, 300, 1.0), 10.0, 10.0);
        let v2 = LabView::fit(Viewport::new(800, 600, 2.0), 10.0, 10.0);
        let p = Point::new(3.0, 7.0);
        let (a, b) = (v1.to_css(p), v2.to_css(p));
        assert!((a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9);
        assert!((v2.scale - 2.0 * v1.scale).abs() < 1e-9);
        assert!((v1.units_for_css_px(2.0) - v2.units_for_css_px(2.0)).abs() < 1e-12);
    }

    #[test]
    fn css_round_trip_and_clip_corners() {
        let v = LabView::fit(Viewport::new(640, 480, 1.5), 20.0, 10.0);
        let p = Point::new(4.25, 9.5);
        let (x, y) = v.to_css(p);
        let q = v.from_css(x, y);
        assert!((q.x - p.x).abs() < 1e-9 && (q.y - p.y).abs() < 1e-9);
        let c = v.to_clip(Point::new(10.0, 5.0));
        assert!(
            c[0].abs() < 1e-6 && c[1].abs() < 1e-6,
            "lab centre is clip centre: {c:?}"
        );
    }

    #[test]
    fn zoom_magnifies_around_the_centre_point_and_keeps_the_lab_in_view() {
        let base = Viewport::new(600, 300, 1.0);
        let v1 = LabView::fit(base, 28.0, 14.0);
        let v2 = LabView::fit(base.zoomed(2.0, (10.0, 5.0)), 28.0, 14.0);
        assert!((v2.scale - 2.0 * v1.scale).abs() < 1e-9);
        let (x, y) = v2.to_pixels(Point::new(10.0, 5.0));
        assert!(
            (x - 300.0).abs() < 1e-9 && (y - 150.0).abs() < 1e-9,
            "{x} {y}"
        );
        // Asking for a corner keeps the lab's edge at the margin, no empty half screen.
        let v3 = LabView::fit(base.zoomed(4.0, (0.0, 0.0)), 28.0, 14.0);
        let (x0, y0) = v3.to_pixels(Point::new(0.0, 0.0));
        assert!(
            (x0 - 8.0).abs() < 1e-9 && (y0 - 292.0).abs() < 1e-9,
            "{x0} {y0}"
        );
        // Out-of-range zooms are clamped; NaN means no zoom.
        assert_eq!(base.zoomed(0.2, (1.0, 1.0)).zoom, 1.0);
        assert_eq!(base.zoomed(1e9, (1.0, 1.0)).zoom, MAX_ZOOM);
        assert_eq!(base.zoomed(f64::NAN, (f64::NAN, 0.0)), base);
    }

    #[test]
    fn degenerate_inputs_do_not_panic() {
        let v = LabView::fit(Viewport::new(0, 0, f64::NAN), 0.0, f64::INFINITY);
        assert!(v.scale.is_finite() && v.scale > 0.0);
    }
}
