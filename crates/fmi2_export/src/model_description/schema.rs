//! The XML shape of `modelDescription.xml` (FMI 2.0 `fmi2ModelDescription.xsd`) as serde
//! structures, element and attribute order as in the schema.

use serde::Serialize;

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
pub(super) struct FmiModelDescription<'a> {
    #[serde(rename = "@fmiVersion")]
    pub(super) fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    pub(super) model_name: &'a str,
    #[serde(rename = "@guid")]
    pub(super) guid: String,
    #[serde(rename = "@description")]
    pub(super) description: &'a str,
    #[serde(rename = "@version")]
    pub(super) version: &'static str,
    #[serde(rename = "@license")]
    pub(super) license: &'static str,
    #[serde(rename = "@generationTool")]
    pub(super) generation_tool: &'static str,
    #[serde(rename = "@generationDateAndTime", skip_serializing_if = "Option::is_none")]
    pub(super) generation_date_and_time: Option<&'a str>,
    #[serde(rename = "@variableNamingConvention")]
    pub(super) variable_naming_convention: &'static str,
    #[serde(rename = "@numberOfEventIndicators", skip_serializing_if = "Option::is_none")]
    pub(super) number_of_event_indicators: Option<usize>,
    #[serde(rename = "ModelExchange", skip_serializing_if = "Option::is_none")]
    pub(super) model_exchange: Option<ModelExchange<'a>>,
    #[serde(rename = "CoSimulation")]
    pub(super) co_simulation: CoSimulation<'a>,
    #[serde(rename = "UnitDefinitions", skip_serializing_if = "Option::is_none")]
    pub(super) unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "LogCategories", skip_serializing_if = "Option::is_none")]
    pub(super) log_categories: Option<LogCategories>,
    #[serde(rename = "DefaultExperiment")]
    pub(super) default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    pub(super) model_variables: ModelVariables<'a>,
    #[serde(rename = "ModelStructure")]
    pub(super) model_structure: ModelStructure,
}

#[derive(Serialize)]
pub(super) struct ModelExchange<'a> {
    #[serde(rename = "@modelIdentifier")]
    pub(super) model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    pub(super) needs_execution_tool: bool,
    #[serde(rename = "@completedIntegratorStepNotNeeded")]
    pub(super) completed_integrator_step_not_needed: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub(super) can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    pub(super) can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    pub(super) can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    pub(super) can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    pub(super) provides_directional_derivative: bool,
}

#[derive(Serialize)]
pub(super) struct CoSimulation<'a> {
    #[serde(rename = "@modelIdentifier")]
    pub(super) model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    pub(super) needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub(super) can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs")]
    pub(super) can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    pub(super) max_output_derivative_order: u32,
    /// Spelled as in the FMI 2.0 schema (sic).
    #[serde(rename = "@canRunAsynchronuously")]
    pub(super) can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub(super) can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    pub(super) can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    pub(super) can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    pub(super) can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    pub(super) provides_directional_derivative: bool,
}

#[derive(Serialize)]
pub(super) struct UnitDefinitions {
    #[serde(rename = "Unit")]
    pub(super) units: Vec<UnitXml>,
}

#[derive(Serialize)]
pub(super) struct UnitXml {
    #[serde(rename = "@name")]
    pub(super) name: &'static str,
    #[serde(rename = "BaseUnit")]
    pub(super) base_unit: BaseUnitXml,
    #[serde(rename = "DisplayUnit", skip_serializing_if = "Option::is_none")]
    pub(super) display_unit: Option<DisplayUnitXml>,
}

#[derive(Serialize)]
pub(super) struct BaseUnitXml {
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none")]
    pub(super) kg: Option<i32>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none")]
    pub(super) m: Option<i32>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none")]
    pub(super) s: Option<i32>,
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none")]
    pub(super) a: Option<i32>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none")]
    pub(super) rad: Option<i32>,
}

#[derive(Serialize)]
pub(super) struct DisplayUnitXml {
    #[serde(rename = "@name")]
    pub(super) name: &'static str,
    #[serde(rename = "@factor", skip_serializing_if = "Option::is_none")]
    pub(super) factor: Option<String>,
    #[serde(rename = "@offset", skip_serializing_if = "Option::is_none")]
    pub(super) offset: Option<String>,
}

#[derive(Serialize)]
pub(super) struct LogCategories {
    #[serde(rename = "Category")]
    pub(super) categories: Vec<Category>,
}

#[derive(Serialize)]
pub(super) struct Category {
    #[serde(rename = "@name")]
    pub(super) name: &'static str,
    #[serde(rename = "@description")]
    pub(super) description: &'static str,
}

#[derive(Serialize)]
pub(super) struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    pub(super) start_time: String,
    #[serde(rename = "@stopTime")]
    pub(super) stop_time: String,
    #[serde(rename = "@stepSize")]
    pub(super) step_size: String,
}

#[derive(Serialize)]
pub(super) struct ModelVariables<'a> {
    #[serde(rename = "ScalarVariable")]
    pub(super) variables: Vec<ScalarVariable<'a>>,
}

#[derive(Serialize)]
pub(super) struct ScalarVariable<'a> {
    #[serde(rename = "@name")]
    pub(super) name: &'a str,
    #[serde(rename = "@valueReference")]
    pub(super) value_reference: u32,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    pub(super) description: Option<&'a str>,
    #[serde(rename = "@causality")]
    pub(super) causality: &'static str,
    #[serde(rename = "@variability")]
    pub(super) variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    pub(super) initial: Option<&'static str>,
    #[serde(rename = "$value")]
    pub(super) value: TypeElement,
}

#[derive(Serialize)]
pub(super) enum TypeElement {
    Real(RealXml),
    Integer(IntegerXml),
    Boolean(BooleanXml),
    String(StringXml),
}

#[derive(Serialize)]
pub(super) struct RealXml {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    pub(super) unit: Option<&'static str>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    pub(super) display_unit: Option<&'static str>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub(super) start: Option<String>,
    #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
    pub(super) derivative: Option<usize>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    pub(super) min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    pub(super) max: Option<String>,
    #[serde(rename = "@nominal", skip_serializing_if = "Option::is_none")]
    pub(super) nominal: Option<String>,
}

#[derive(Serialize)]
pub(super) struct IntegerXml {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub(super) start: Option<i32>,
}

#[derive(Serialize)]
pub(super) struct BooleanXml {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub(super) start: Option<bool>,
}

/// Its `start` is the text as it is: the serializer escapes `<`, `&` and the quotes, and
/// [`super::render`] the line breaks and tabs, which an XML parser would turn into spaces.
#[derive(Serialize)]
pub(super) struct StringXml {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub(super) start: Option<String>,
}

#[derive(Serialize)]
pub(super) struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none")]
    pub(super) outputs: Option<Unknowns>,
    #[serde(rename = "Derivatives", skip_serializing_if = "Option::is_none")]
    pub(super) derivatives: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Option::is_none")]
    pub(super) initial_unknowns: Option<Unknowns>,
}

#[derive(Serialize)]
pub(super) struct Unknowns {
    #[serde(rename = "Unknown")]
    pub(super) unknowns: Vec<UnknownXml>,
}

#[derive(Serialize)]
pub(super) struct UnknownXml {
    #[serde(rename = "@index")]
    pub(super) index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    pub(super) dependencies: Option<String>,
    #[serde(rename = "@dependenciesKind", skip_serializing_if = "Option::is_none")]
    pub(super) dependencies_kind: Option<String>,
}
