"""Campaigns: many independent runs over a grid of settings, on Ray (``shipsim campaign``).

A campaign (:mod:`shipsim.campaign.config`) sweeps config keys of a base scenario over a grid
with several seeds; each run is executed by :mod:`shipsim.campaign.runs` (one Ray task per
run, :mod:`shipsim.campaign.execute`) and recorded as it finishes in one Zarr store
(:mod:`shipsim.campaign.store`) that a stopped campaign resumes from. The shipped campaigns'
figures are drawn by :mod:`shipsim.campaign.figures`.
"""

from shipsim.campaign.config import Campaign, campaign_from_mapping, load_campaign
from shipsim.campaign.execute import run_campaign
from shipsim.campaign.store import open_results, read_log

__all__ = ["Campaign", "load_campaign", "campaign_from_mapping", "run_campaign",
           "open_results", "read_log"]
