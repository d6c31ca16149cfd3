//! `documentation/index.html` inside a `.fmu`: one page layout for every FMU of the workspace, the
//! model's own sections in the middle and its variable table (generated from the table) at the end.

use crate::model_description::xml_escape;
use crate::model_interface::ModelInfo;
use crate::variables::{html_table_rows, Variable};

/// The complete HTML page of a model: title and description from `info`, then `sections` (the
/// model's own HTML, `<h2>` sections), then the variables of `table`.
pub fn documentation_page<K>(info: &ModelInfo, sections: &str, table: &[Variable<K>]) -> String {
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head><meta charset="utf-8"><title>{name} FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}</style>
</head>
<body>
<h1>{name} &mdash; FMI 2.0 and FMI 3.0 Co-Simulation FMU, version {version}</h1>
<p>{description}.</p>
{sections}<h2>Variables</h2>
<table>
<tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>
{rows}</table>
</body>
</html>
"#,
        name = info.model_name,
        version = info.version,
        description = xml_escape(info.description),
        rows = html_table_rows(table),
    )
}
