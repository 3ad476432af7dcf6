//! Zips an unpacked FMU folder into a `.fmu` (deflate), reproducibly: entries
//! sorted by path, fixed timestamps, forward slashes.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// Every file below `root`, as (path relative to `root` with `/`, full path), sorted.
pub fn files_below(root: &Path) -> io::Result<Vec<(String, PathBuf)>> {
    let mut out = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in fs::read_dir(&dir)? {
            let path = entry?.path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let rel = path.strip_prefix(root).expect("below root");
                let name: Vec<String> =
                    rel.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
                out.push((name.join("/"), path));
            }
        }
    }
    out.sort();
    Ok(out)
}

/// Writes `fmu` as a zip of everything below `unpacked`.
pub fn zip_dir(unpacked: &Path, fmu: &Path) -> io::Result<()> {
    let mut zip = ZipWriter::new(fs::File::create(fmu)?);
    let base = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default());
    for (name, path) in files_below(unpacked)? {
        let mode = if name.starts_with("binaries/") { 0o755 } else { 0o644 };
        zip.start_file(name.as_str(), base.unix_permissions(mode)).map_err(io::Error::other)?;
        zip.write_all(&fs::read(&path)?)?;
    }
    zip.finish().map_err(io::Error::other)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zips_and_reads_back() {
        let tmp = std::env::temp_dir().join(format!("packager-zip-test-{}", std::process::id()));
        let unpacked = tmp.join("unpacked");
        fs::create_dir_all(unpacked.join("binaries/linux64")).unwrap();
        fs::write(unpacked.join("modelDescription.xml"), "<x/>").unwrap();
        fs::write(unpacked.join("binaries/linux64/M.so"), [0u8, 1, 2, 3]).unwrap();
        let fmu = tmp.join("M.fmu");
        zip_dir(&unpacked, &fmu).unwrap();
        let mut archive = zip::ZipArchive::new(fs::File::open(&fmu).unwrap()).unwrap();
        let names: Vec<String> = archive.file_names().map(String::from).collect();
        assert_eq!(names, ["binaries/linux64/M.so", "modelDescription.xml"]);
        let mut so = archive.by_name("binaries/linux64/M.so").unwrap();
        assert_eq!(so.compression(), CompressionMethod::Deflated);
        let mut bytes = Vec::new();
        io::Read::read_to_end(&mut so, &mut bytes).unwrap();
        assert_eq!(bytes, [0, 1, 2, 3]);
        fs::remove_dir_all(&tmp).unwrap();
    }
}
