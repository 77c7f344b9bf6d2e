//! Lab / Grid / Parameters XML and micromouse text: parsing with located diagnostics, writing.
