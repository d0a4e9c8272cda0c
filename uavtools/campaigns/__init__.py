"""Campaigns: envelope sweeps and Monte Carlo runs of many independent cases.

specification (:mod:`~uavtools.campaigns.spec`, parameters in :mod:`~uavtools.campaigns.parameters`)
-> cases run chunk by chunk (:mod:`~uavtools.campaigns.cases`; what a case of each kind does, its
fields and its records: the registry :mod:`~uavtools.campaigns.kinds`) on an executor
(:mod:`~uavtools.campaigns.executors`: this process, local processes, Dask) -> one record per case in
the results folder (:mod:`~uavtools.campaigns.store`) -> summary and plots
(:mod:`~uavtools.campaigns.report`).
"""

from .campaign import CampaignResult, campaign
from .parameters import describe_parameters
from .spec import CampaignSpec, Case, Dispersion, load_spec

__all__ = ["campaign", "CampaignResult", "CampaignSpec", "Case", "Dispersion", "load_spec",
           "describe_parameters"]
