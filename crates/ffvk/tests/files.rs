//! Texture files: colour types, orientation, truncated/corrupt/forged files.

use std::io::Write;

use ffvk::files::{load, FileError};

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("ffvk-files-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

#[test]
fn png_grey_and_rgb_load_bottom_row_first() {
    let p = tmp("grey.png");
    let mut img = image::GrayImage::new(2, 2);
    img.put_pixel(0, 0, image::Luma([10])); // top-left
    img.put_pixel(0, 1, image::Luma([200])); // bottom-left
    img.save(&p).unwrap();
    let t = load(&p).unwrap();
    assert_eq!((t.width, t.height), (2, 2));
    assert_eq!(&t.rgba[0..4], &[200, 200, 200, 255], "first row is the bottom one");
    assert_eq!(&t.rgba[8..12], &[10, 10, 10, 255]);
    let p = tmp("rgb16.png");
    let img = image::ImageBuffer::<image::Rgb<u16>, _>::from_pixel(1, 1, image::Rgb([65535, 0, 32896]));
    img.save(&p).unwrap();
    assert_eq!(load(&p).unwrap().rgba, vec![255, 0, 128, 255]);
    let p = tmp("x.jpg");
    image::RgbImage::from_pixel(8, 8, image::Rgb([0, 128, 255])).save(&p).unwrap();
    let t = load(&p).unwrap();
    assert!(t.rgba[0] < 10 && (t.rgba[1] as i32 - 128).abs() < 8 && t.rgba[2] > 245, "{:?}", &t.rgba[..4]);
}

#[test]
fn truncated_corrupt_missing_and_forged_files_fail_cleanly() {
    assert!(matches!(load(std::path::Path::new("/nonexistent/x.png")), Err(FileError::Io { .. })));
    let p = tmp("good.png");
    image::RgbaImage::from_pixel(64, 64, image::Rgba([1, 2, 3, 4])).save(&p).unwrap();
    let bytes = std::fs::read(&p).unwrap();
    for cut in [8usize, 20, 40, bytes.len() / 2, bytes.len() - 5] {
        let q = tmp(&format!("cut{cut}.png"));
        std::fs::write(&q, &bytes[..cut]).unwrap();
        assert!(load(&q).is_err(), "truncated at {cut} must fail");
    }
    let q = tmp("garbage.png");
    std::fs::write(&q, b"not an image at all").unwrap();
    assert!(load(&q).is_err());
    // A PNG header claiming 60000×60000 pixels: refused without allocating 14 GB.
    let mut forged = bytes[..16].to_vec();
    forged.extend_from_slice(&60000u32.to_be_bytes());
    forged.extend_from_slice(&60000u32.to_be_bytes());
    forged.extend_from_slice(&bytes[24..]);
    let q = tmp("forged.png");
    std::fs::File::create(&q).unwrap().write_all(&forged).unwrap();
    assert!(matches!(load(&q), Err(FileError::Decode { .. })));
}
