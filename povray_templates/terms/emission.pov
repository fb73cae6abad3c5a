//! Term `emission`: ke * C is POV-Ray 3.7's emission; {{ke}} is one number for a grey ke,
//! "rgb <r, g, b>" otherwise.
    emission {{ke}}
