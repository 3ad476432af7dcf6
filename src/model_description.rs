//! modelDescription.xml rendered from the variable table (owned by the packaging work).
