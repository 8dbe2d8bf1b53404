"""process(): the one place that knows the order of the stages of a survey day.

raw logs → pings and GNSS epochs on one UTC base → antenna attitude and reference point → pings
positioned (transducer via lever arm) → chainage/offset on the centreline → passes and QC flags →
tide at (chainage, time) → reduction to chart datum → profiles → products. Each stage is a function of
its subpackage; this module only runs them in order and keeps what they produce.
"""

from __future__ import annotations

import logging
import time as _time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from tqdm.auto import tqdm

from .centreline.line import Centreline
from .centreline.survey import survey_centreline
from .config import SurveyConfig, load_config
from .dredge import Template, read_template
from .errors import CentrelineError, TideError
from .flags import HEIGHT_REJECTING, Flag, flag_names, rejecting_flags
from .geodesy import Projector, crs_warning, resolve_crs
from .position.epochs import check_baseline, position_epochs, position_pings
from .position.gnss import read_antennas
from .position.overlap import check_time_overlap
from .products.files import GRID_PRODUCTS, PRODUCTS, RUN_FILES, area_skipped, check_outputs
from .products.folder import OutputFolder
from .products.surface import grid_params
from .products.writer import write_products
from .sim.truth import compare_with_truth
from .soundings.calibrate import corrected_depth, latency_check
from .soundings.lines import along_lines, assign_lines, read_plan, split_lines
from .soundings.passes import area_passes, assign_passes
from .soundings.pings import read_pings
from .soundings.profile import bin_by_chainage
from .soundings.qc import flag_soundings
from .soundings.reduce import reduce_soundings
from .soundings.tvu import best_order, sounder_sigma, sounding_tvu, unmeasured_heave_sigma
from .surface.grid import check_surface_fits
from .summary import survey_summary
from .tide import GaugeSource, RiverTide, read_gauge_sources
from .tide.at_boat import tide_at_boat
from .tide.gauges import area_tide, place_gauges
from .tide.separation import SeparationModel, build_separation

__all__ = ["process", "SurveyResult"]

log = logging.getLogger(__name__)


@dataclass
class SurveyResult:
    """Everything a survey day produced, for notebooks and for the product writers."""

    config: SurveyConfig
    crs: object
    soundings: pd.DataFrame          # one row per ping, every ping, with flags
    epochs: pd.DataFrame             # GNSS epochs: reference point, attitude, speed, pass
    centreline: Centreline | None    # None in an area survey (centreline.mode = "none")
    centreline_source: str
    gauges: list[GaugeSource]
    tide: RiverTide | None
    profile: pd.DataFrame            # depth below CD per pass and chainage bin
    cd_profile: pd.DataFrame         # CD ellipsoidal height per pass and chainage bin
    summary: dict = field(default_factory=dict)
    separation: SeparationModel | None = None  # CD height model from this day's GNSS surface and tide tables
    lines: pd.DataFrame | None = None  # survey lines (cross-sections, long lines): one row each, with geometry
    template: Template | None = None   # the [dredge] template, checked on the centreline
    skipped: dict = field(default_factory=dict)  # product → why it is not made (an area survey has no centreline)

    @property
    def area(self) -> bool:
        """An area survey (harbour, lake): no centreline, no chainage; lines and bed surface in x, y."""
        return self.centreline is None


class _Stages:
    """Times the named stages (``timings``: stage → seconds, for summary.json's ``timings_s``) and shows them
    as a tqdm bar (silent when disabled)."""

    def __init__(self, names, enabled: bool):
        self._bar = None
        if enabled:
            # disable=None: no bar when stderr is not a terminal (CI logs, pipes)
            self._bar = tqdm(total=len(names), unit="stage", disable=None,
                             bar_format="{l_bar}{bar:20}| {n}/{total} {postfix}")
        self.timings: dict[str, float] = {}
        self._t0 = None
        self._name = None

    def __call__(self, name: str):
        now = _time.perf_counter()
        if self._name is not None:
            # setdefault: the products stage times itself up to writing summary.json (write_products)
            self.timings.setdefault(self._name, round(now - self._t0, 3))
            if self._bar:
                self._bar.update(1)
        self._name, self._t0 = name, now
        if self._bar and name:
            self._bar.set_postfix_str(name)

    def close(self):
        self("")
        if self._bar:
            self._bar.close()


class _Warnings(list):
    """The run's warnings about its inputs and settings: each logged (the console) and kept for summary.json's
    ``warnings``; ``None`` (nothing to warn about) is ignored."""

    def __call__(self, message: str | None) -> None:
        if message:
            log.warning("%s", message)
            self.append(message)


#: the stages of a run in order, as summary.json's ``timings_s`` names them (with "read config" first: the
#: configuration read and the output folder locked); the last three only when they run
STAGES = ["read sounder", "read GNSS", "position", "centreline", "QC", "tide", "reduce", "summary",
          "latency estimate", "truth", "products"]


def _stages(cfg: SurveyConfig, writes: bool) -> list[str]:
    """The stages this run goes through: the latency estimate with ``qc.estimate_latency``, the comparison
    with truth with ``truth.dir``, the products with an output folder."""
    skip = {"latency estimate"} if not cfg.qc.estimate_latency else set()
    skip |= {"truth"} if cfg.truth.dir is None else set()
    skip |= {"products"} if not writes else set()
    return [name for name in STAGES if name not in skip]


def process(config, outdir=None, *, overwrite: bool = False, progress: bool = False,
            products=None) -> SurveyResult:
    """Process one survey day described by ``survey.toml``; write products to ``outdir`` when given.

    ``outdir`` is locked for the run and its products are replaced as one set when the run ends
    (:mod:`riverdepth.products.folder`): interrupted, it keeps the previous set.
    """
    t_start = _time.perf_counter()
    cfg = config if isinstance(config, SurveyConfig) else load_config(config)
    if outdir is None:
        result, stage = _process(cfg, None, t_start, progress=progress, products=products)
        stage.close()
        return result
    check_outputs(outdir, overwrite=overwrite)
    with OutputFolder(outdir, RUN_FILES) as folder:
        result, stage = _process(cfg, folder, t_start, progress=progress, products=products)
        # written once the stages' working arrays are gone: a million-ping day's products peak ~0.2 GB lower
        stage("products")
        result.summary["processing_time_s"] = round(_time.perf_counter() - t_start, 2)
        with folder.staged() as into:
            if result.separation is not None and (products is None or "separation" in products):
                result.separation.write(into / "cd_separation.csv")
            write_products(result, into, products=products, shown=folder.shown, run_started=t_start)
        stage.close()
        return result


def _process(cfg: SurveyConfig, folder: OutputFolder | None, t_start: float, *, progress: bool,
             products) -> tuple[SurveyResult, _Stages]:
    """The day's stages up to the products (which :func:`process` writes): the result and its stage timer."""
    stage = _Stages(_stages(cfg, folder is not None), progress)
    stage.timings["read config"] = round(_time.perf_counter() - t_start, 3)

    stage("read sounder")
    pings, sounder_acc = read_pings(cfg.sounder, date=cfg.survey.date, config_path=cfg.path)
    stage("read GNSS")
    antennas, gnss_acc = read_antennas(cfg.gnss, date=cfg.survey.date)
    port = antennas["port"]
    check_time_overlap(pings.time.to_numpy(), port["time"], sounder=cfg.sounder.log,
                       gnss=cfg.gnss.port_pos or cfg.gnss.nmea, max_gap_s=cfg.gnss.max_gap_s)
    crs = resolve_crs(cfg.survey.crs, port["lon"], port["lat"], key=f"{cfg.path}: survey.crs")
    warned = _Warnings()
    warned(crs_warning(crs, port["lon"], port["lat"], key=f"{cfg.path}: survey.crs"))
    projector = Projector(crs)

    baseline, warning = check_baseline(cfg.vessel, antennas, port_file=cfg.gnss.port_pos,
                                       starboard_file=cfg.gnss.starboard_pos)
    warned(warning)

    stage("position")
    epochs = position_epochs(cfg.vessel, antennas, projector)
    sound = position_pings(cfg.vessel, cfg.gnss, pings, epochs)

    stage("centreline")
    all_gauges = read_gauge_sources(cfg.tide.tables) if cfg.tide.tables is not None else []
    area = cfg.centreline.mode == "none"
    located = sound.positioned.to_numpy()
    skipped = area_skipped(cfg) if area else {}
    if area:  # no river axis: no chainage, offset or BEYOND_CENTRELINE
        centreline, cl_source = None, "none (centreline.mode = 'none': an area survey)"
        s, n, beyond = np.full(len(sound), np.nan), np.full(len(sound), np.nan), np.zeros(len(sound), bool)
        epochs["chainage_m"] = np.full(len(epochs), np.nan)
        template = None
    else:
        centreline, cl_source = survey_centreline(cfg.centreline, crs, epochs, all_gauges, projector,
                                                  config_path=cfg.path)
        # in time order, so that a sounding near a tight meander's neck stays on the limb the boat is on
        s, n, beyond = centreline.locate(sound.x.to_numpy(), sound.y.to_numpy(), max_offset=cfg.qc.max_offset_m,
                                         time=sound.time.to_numpy())
        if located.any() and beyond[located].mean() > 0.5:
            share = beyond[located].mean()
            raise CentrelineError(f"{cl_source}: the centreline does not reach the survey: {share:.0%} "
                                  f"of the soundings lie beyond its ends or more than qc.max_offset_m = "
                                  f"{cfg.qc.max_offset_m:.0f} m from it; check the file and its CRS, or omit "
                                  "centreline.file to fit one from the track")
        epochs["chainage_m"] = centreline.locate(epochs.x.to_numpy(), epochs.y.to_numpy(),
                                                 time=epochs.time.to_numpy())[0]
        # a bad template is refused here, not after the day's processing
        template = (None if cfg.dredge.template is None
                    else read_template(cfg.dredge.template, centreline).check_on(centreline))
    sound["chainage_m"], sound["offset_m"] = s, n
    if folder is not None and set(products or PRODUCTS) & GRID_PRODUCTS:  # a too-fine cell: refused before the work
        on = located & ~beyond
        xs, ns = (sound.x.to_numpy(), sound.y.to_numpy()) if area else (s, n)
        check_surface_fits(centreline, xs[on], ns[on], grid_params(cfg.products),
                           f"{cfg.path}: products.cell_m = {cfg.products.cell_m:g}")

    stage("QC")
    rejecting = rejecting_flags(cfg.ppk)
    sound["depth_m"], tilt_flags = corrected_depth(cfg.sounder, cfg.qc, cfg.vessel.pitch_deg, sound)
    flags = flag_soundings(cfg.qc, cfg.vessel, sound, beyond, sound.time_flags.to_numpy() | tilt_flags)
    passes = area_passes if area else assign_passes
    epochs["pass"], sound["pass"], sound["pass_name"], directions = passes(epochs, sound, cfg.qc.stop_speed_ms)
    plan = read_plan(cfg.survey.plan) if cfg.survey.plan is not None else None
    lines = split_lines(epochs, centreline, plan=plan, max_gap_s=cfg.gnss.max_gap_s, crs=crs)
    epochs["survey_line"], epochs["line_kind"] = lines.epoch_line, lines.epoch_kind
    sound["survey_line"], sound["line_kind"] = assign_lines(epochs, lines, sound)

    stage("tide")
    if area:
        gauges, gauges_left_out, tide, s_tide = area_tide(cfg.tide, all_gauges, located)
    else:
        gauges, gauges_left_out = place_gauges(all_gauges, centreline, max_offset_m=cfg.qc.max_offset_m)
        if all_gauges and not gauges:
            raise TideError(f"{cfg.tide.tables}: no gauge lies on or near the centreline "
                            f"({'; '.join(g['name'] + ': ' + g['reason'] for g in gauges_left_out)})")
        tide = RiverTide(gauges, [g.chainage_m for g in gauges], beyond=cfg.tide.beyond_gauges) if gauges else None
        s_tide = s
    surface = sound.transducer_height_m.to_numpy() + sound.transducer_draft_m.to_numpy()
    at_boat = tide_at_boat(cfg.tide, tide, s_tide, sound.time.to_numpy(), surface, located)
    flags |= at_boat.flags
    sound["tide_m"], sound["tide_uncertainty_m"] = at_boat.level_m, at_boat.uncertainty_m

    stage("reduce")
    red = reduce_soundings(sound.depth_m.to_numpy(), sound.transducer_height_m.to_numpy(),
                           sound.transducer_draft_m.to_numpy(), at_boat.level_m)
    for key, val in red.items():
        sound[key] = val
    sound["depth_cd_m"] = np.where(flags & (Flag.NO_DEPTH | Flag.NO_POSITION), np.nan, sound.depth_cd_m)
    sound["qc_flags"] = flags
    sound["qc_flag_names"] = flag_names(flags)
    good = (flags & rejecting) == 0
    sound["accepted"] = good
    heave = sound.heave_m.to_numpy()
    unmeasured = None
    if (good & ~np.isfinite(heave)).any():  # no good GNSS heights there: the waves stay in the depths
        unmeasured = unmeasured_heave_sigma(sound.time.to_numpy(), sound.depth_m.to_numpy(), good,
                                            sounder_sigma_m=sounder_sigma(sound.depth_m.to_numpy()))
    sound["tvu_m"] = sounding_tvu(cfg.vessel, sound.depth_cd_m.to_numpy(), sound.gnss_sdu_m.to_numpy(),
                                  sound.tide_uncertainty_m.to_numpy(), two_antennas="starboard" in antennas,
                                  gnss_flags=sound.gnss_flags.to_numpy(), heave_m=heave, unmeasured_heave_m=unmeasured,
                                  heights_reduce=cfg.tide.mode == "gnss")
    sound["iho_order"] = best_order(sound.tvu_m.to_numpy(), sound.depth_cd_m.to_numpy())
    # profiles: along the river per pass, or (area survey) along each survey line
    if area:
        s_prof = along_lines(lines.table, sound.survey_line.to_numpy(), sound.x.to_numpy(), sound.y.to_numpy())
        line_no = sound.survey_line.to_numpy()
        names = np.where(line_no > 0, np.char.add("line ", line_no.astype(str)), "").astype(object)
    else:
        s_prof, names = s, sound.pass_name.to_numpy()
    profile = bin_by_chainage(s_prof[good], red["depth_cd_m"][good], names[good], cfg.qc.profile_bin_m,
                              name="depth_cd_m")
    cd_ok = good & ((flags & (Flag.STOPPED | HEIGHT_REJECTING)) == 0)
    cd_profile = bin_by_chainage(s_prof[cd_ok], red["cd_height_m"][cd_ok], names[cd_ok], cfg.qc.cd_bin_m,
                                 name="cd_height_m")
    separation = None
    if not area and cfg.tide.mode == "tables" and at_boat.from_tables is not None and cd_ok.sum() > 0:
        times = sound.time.to_numpy()
        separation = build_separation(
            s[cd_ok], red["cd_height_m"][cd_ok], names[cd_ok], bin_m=cfg.qc.cd_bin_m,
            tide_uncertainty=at_boat.uncertainty_m[cd_ok],
            meta={"crs": crs.to_string(), "centreline": cl_source, "survey": cfg.survey.name,
                  "tide_tables": str(cfg.tide.tables), "time_span": f"{np.nanmin(times)} / {np.nanmax(times)}"})
    result = SurveyResult(cfg, crs, sound, epochs, centreline, cl_source, gauges, tide, profile, cd_profile, {},
                          separation, lines.table, template, skipped)

    stage("summary")
    result.summary = survey_summary(result, inputs={"sounder": sounder_acc, "gnss": gnss_acc}, directions=directions,
                                    gauges_left_out=gauges_left_out, tide_at_boat=at_boat)
    result.summary["warnings"] = list(warned)
    if baseline:
        result.summary["antenna_baseline"] = baseline
    if area:  # one note per product that needs a centreline
        result.summary["not_produced"] = dict(skipped)
    if cfg.qc.estimate_latency:
        stage("latency estimate")
        result.summary["sounder_latency"] = latency_check(cfg.sounder.latency_s, sound, flags, rejecting)
    if cfg.truth.dir is not None:
        stage("truth")
        result.summary["truth"] = compare_with_truth(cfg.truth.dir, sound, flags, directions)

    result.summary["timings_s"] = stage.timings  # the products stage adds its own entry and its parts
    return result, stage
