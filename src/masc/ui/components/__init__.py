"""Building blocks every toolbox page uses: the header, the scenario editor, the Run panel, the results view.

The scenario editor renders the form of :mod:`masc.ui.forms`; the Run panel starts a :class:`~masc.ui.jobs.RunJob`
(``masc.sim.registry.execute`` in a worker thread); the results view reads the published run folder (metrics,
PNG plots, the GIF animation) and offers it as a zip. The UI computes nothing itself.

One module per part: :mod:`.layout` (header, titles, formatting, error box), :mod:`.inputs` (uploads, form
fields, tables, matrices), :mod:`.editor` (scenario editors), :mod:`.running` (Run panel), :mod:`.results`
(results view, playback). Pages use them through this package (``from masc.ui import components as c``).
"""

from masc.ui.components.editor import MainParamsEditor, ScenarioEditor, example_scenarios
from masc.ui.components.inputs import (
    MatrixInput,
    TableInput,
    field_input,
    problems_text,
    safe_file_name,
    save_upload,
    save_uploads,
    upload_button,
)
from masc.ui.components.layout import NAV_LABELS, error_box, format_value, header, page_title, run_url
from masc.ui.components.results import Playback, ResultsView
from masc.ui.components.running import RunPanel

__all__ = [
    "NAV_LABELS",
    "MainParamsEditor",
    "MatrixInput",
    "Playback",
    "ResultsView",
    "RunPanel",
    "ScenarioEditor",
    "TableInput",
    "error_box",
    "example_scenarios",
    "field_input",
    "format_value",
    "header",
    "page_title",
    "problems_text",
    "run_url",
    "safe_file_name",
    "save_upload",
    "save_uploads",
    "upload_button",
]
