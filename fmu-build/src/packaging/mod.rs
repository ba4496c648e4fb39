//! The build pipeline: compiling the library (with the portable link), checking its exports
//! and what it needs of the system, writing both standards' model descriptions from the
//! variable table, and packing the `.fmu` archives with their documentation, reference
//! results and (FMI 3.0) terminals and icons; the guide's generated reference tables.

pub mod content;
pub mod dependencies;
pub mod documentation;
pub mod markup;
pub mod package;
pub mod pipeline;
pub mod portable;
pub mod reference;
pub mod related;
pub mod schematic;
pub mod symbols;
pub mod terminals;
pub mod xml;
pub mod xml3;
