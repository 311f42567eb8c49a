// The page header: what is served (kind and name, once), the live badge, the per-case summary
// line and the link to the summary image. /api/campaign: {kind, name (the directory's name),
// manifest, summary, live} (docs/http-api.md).
import { readCaseSummaries } from './results.js';

// "campaign live (web-live)" for a campaign served from out/live whose file names it web-live;
// just "campaign" for a directory called campaign; "trial block_s0_c1_ode_seed1" for a trial.
// The kind is left out when the name already says it, the campaign's own name when it is the
// directory's.
export function sourceTitle(campaign) {
  const kind = campaign.kind ?? 'directory';
  const name = campaign.name ?? '';
  const own = campaign.manifest?.campaign?.name;
  const parts = name.toLowerCase() === kind.toLowerCase() || name === '' ? [name || kind] : [kind, name];
  if (typeof own === 'string' && own !== '' && own !== name) parts.push(`(${own})`);
  return parts.join(' ');
}

export function showSource(dom, campaign) {
  if (!campaign) {
    dom.sourceName.textContent = 'no data';
    return;
  }
  dom.sourceName.textContent = sourceTitle(campaign);
  dom.liveBadge.hidden = !campaign.live;
  dom.followBox.hidden = !campaign.live;
  const cases = readCaseSummaries(campaign.summary);
  if (cases) {
    dom.summaryLine.textContent = cases
      .map((s) => {
        const eps = s.meanEpsilon === null ? '' : `, mean ε ${s.meanEpsilon.toFixed(3)}`;
        return `case ${s.caseId}: ${s.successes ?? '?'} of ${s.trials ?? '?'} successes${eps}`;
      })
      .join(' · ');
  }
  // The summary image exists once a campaign has ended (summary.json is written with it).
  dom.summaryImage.hidden = !(campaign.kind === 'campaign' && cases);
}
