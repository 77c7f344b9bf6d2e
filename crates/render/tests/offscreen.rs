//! GPU smoke test: the sample frame rendered offscreen has wall colour on the walls and floor
//! colour on plain floor. Prints SKIP and passes when the machine has no adapter.

use rato_render::{palette, sample, scene, Layers, Viewport};
use rato_types::Point;

fn near(a: &[u8], b: [u8; 4], tol: u8) -> bool {
    a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= tol)
}

#[test]
fn offscreen_sample_frame_or_skip() {
    let instance =
        wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
    let gpu = match pollster::block_on(rato_render::init(&instance, None)) {
        Ok(g) => g,
        Err(e) => {
            eprintln!("SKIP: no native adapter: {e}");
            return;
        }
    };
    eprintln!("native adapter: {:?} {}", gpu.info.backend, gpu.info.name);
    let (w, h) = (280u32, 160u32);
    let frame = sample::frame();
    let mesh = scene::build(&frame, Layers(Layers::WALLS), Viewport::new(w, h, 1.0));
    let px = rato_render::gpu::render_offscreen(&gpu, &mesh, w, h).expect("render");
    let at = |p: Point| {
        let (x, y) = mesh.view().to_pixels(p);
        let i = ((y as u32) * w + x as u32) as usize * 4;
        px[i..i + 4].to_vec()
    };
    assert!(
        near(&at(Point::new(5.0, 3.5)), palette::WALL.0, 2),
        "wall: {:?}",
        at(Point::new(5.0, 3.5))
    );
    assert!(
        near(&at(Point::new(9.5, 2.5)), palette::WALL.0, 2),
        "L wall"
    );
    assert!(
        near(&at(Point::new(11.0, 3.0)), palette::FLOOR.0, 2),
        "notch floor: {:?}",
        at(Point::new(11.0, 3.0))
    );
    assert!(
        near(&px[0..4], palette::BACKGROUND.0, 2),
        "background: {:?}",
        &px[0..4]
    );
    // The robot body (drawn on top of everything).
    assert!(near(&at(Point::new(2.0, 0.75)), palette::ROBOT.0, 2));
}
