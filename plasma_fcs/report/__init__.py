"""The flying-qualities report: its data, tables, sections and rendering.

Owns what a report holds (`data`: `ReportOptions`, `ReportData`), its tables (`tables`),
sections (`sections` and one module per part), rendering to Markdown and HTML (`render`), the
report folder (`folder`) and the build itself (`build`: `build_report`).

May import: `plasma_fcs.studies` and everything below it.
"""

from plasma_fcs.report.build import build_report
from plasma_fcs.report.data import ReportData, ReportOptions

__all__ = ["ReportData", "ReportOptions", "build_report"]
