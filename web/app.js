/* app.js -- the form, the library call (drawbar_web.c, through WebAssembly),
 * the chart and the tables.  No physics here: every number shown comes from
 * libdrawbar; the JavaScript only converts units for display, builds the
 * tractor file the library reads, and draws. */
'use strict';

const SI = { kg: 1, lb: 0.45359237, m: 1, in: 0.0254, cm: 0.01, bar: 1e5,
  psi: 4.4482216152605 / (0.0254 * 0.0254), kN: 1000, lbf: 4.4482216152605,
  kPa: 1000, 'km/h': 1 / 3.6, mph: 0.44704, '%': 0.01, '': 1, ft: 0.3048,
  'g/cm3': 1000, 'L/ha': 1e-7, 'gal/ac': 3.785411784e-3 / 4046.8564224, 'L/h': 1e-3 / 3600, 'gal/h': 3.785411784e-3 / 3600 };

/* The form: id, label, where the value goes (section and key of the tractor
 * file, or soil / job / ballast), metric and imperial unit, preset field. */
const FIELDS = [
  { id: 'mass', box: 'tractor', sec: 'tractor', key: 'mass', label: 'Mass', u: ['kg', 'lb'], pre: 'mass' },
  { id: 'front_share', box: 'tractor', sec: 'tractor', key: 'front_axle_share', label: 'Front-axle share of weight', u: ['%', '%'], pre: 'front_share' },
  { id: 'B', box: 'tractor', sec: 'tractor', key: 'B', label: 'Wheelbase', u: ['m', 'in'], pre: 'B' },
  { id: 'h', box: 'tractor', sec: 'tractor', key: 'h', label: 'Hitch height', u: ['m', 'in'], pre: 'h' },
  { id: 'L', box: 'tractor', sec: 'tractor', key: 'lead', label: 'Front-wheel lead', u: ['%', '%'], pre: 'L',
    help: 'How much faster the front wheels turn than the rear ones with the front axle engaged (from the gearbox ratios), typically 1 to 7 %.' },
  { id: 'eta_tr', box: 'tractor', sec: 'tractor', key: 'eta_tr', label: 'Transmission efficiency', u: ['%', '%'], pre: 'eta_tr' },
  { id: 'drive', box: 'tractor', sec: 'tractor', key: 'drive', label: 'Drive', select: [['mfwd', 'MFWD (front axle driven)'], ['2wd', '2WD (rear only)']], pre: 'drive' },
  { id: 'wheel_model', box: 'tractor', sec: 'tractor', key: 'wheel_model', label: 'Tyre model', select: [], def: 'wong-reece',
    help: 'Wong-Reece: from the soil\u2019s strength parameters (the default; needed for the tyre-pressure advice). The others are empirical formulas on the soil\u2019s cone index (penetrometer reading).' },
  { id: 'des_f', box: 'tyre', sec: 'front_tyres', key: 'designation', label: 'Front tyre designation', u: ['', ''], text: true, ph: 'e.g. 480/70R28' },
  { id: 'r_f', box: 'tyre', sec: 'front_tyres', key: 'r', label: 'Front rolling radius', u: ['m', 'in'], pre: 'r_f' },
  { id: 'b_f', box: 'tyre', sec: 'front_tyres', key: 'b', label: 'Front tyre width (blank: from designation)', u: ['m', 'in'], pre: 'b_f' },
  { id: 'd_f', box: 'tyre', sec: 'front_tyres', key: 'd', label: 'Front tyre overall diameter (blank: 2 × rolling radius)', u: ['m', 'in'], pre: 'd_f', zeroBlank: true },
  { id: 'h_s_f', box: 'tyre', sec: 'front_tyres', key: 'h_s', label: 'Front tyre section height (blank: 0.65 × width)', u: ['m', 'in'], pre: 'h_s_f', zeroBlank: true },
  { id: 'p_f', box: 'tyre', sec: 'front_tyres', key: 'pressure', label: 'Front inflation (blank: at the operating pressure)', u: ['bar', 'psi'], pre: 'p_f', zeroBlank: true },
  { id: 'po_f', box: 'tyre', sec: 'front_tyres', key: 'operating_pressure', label: 'Front operating (tested) pressure (blank: not known)', u: ['bar', 'psi'], pre: 'po_f', zeroBlank: true },
  { id: 'des_r', box: 'tyre', sec: 'rear_tyres', key: 'designation', label: 'Rear tyre designation', u: ['', ''], text: true, ph: 'e.g. 600/65R38' },
  { id: 'r_r', box: 'tyre', sec: 'rear_tyres', key: 'r', label: 'Rear rolling radius', u: ['m', 'in'], pre: 'r_r' },
  { id: 'b_r', box: 'tyre', sec: 'rear_tyres', key: 'b', label: 'Rear tyre width (blank: from designation)', u: ['m', 'in'], pre: 'b_r' },
  { id: 'd_r', box: 'tyre', sec: 'rear_tyres', key: 'd', label: 'Rear tyre overall diameter (blank: 2 × rolling radius)', u: ['m', 'in'], pre: 'd_r', zeroBlank: true },
  { id: 'h_s_r', box: 'tyre', sec: 'rear_tyres', key: 'h_s', label: 'Rear tyre section height (blank: 0.65 × width)', u: ['m', 'in'], pre: 'h_s_r', zeroBlank: true },
  { id: 'p_r', box: 'tyre', sec: 'rear_tyres', key: 'pressure', label: 'Rear inflation (blank: at the operating pressure)', u: ['bar', 'psi'], pre: 'p_r', zeroBlank: true },
  { id: 'po_r', box: 'tyre', sec: 'rear_tyres', key: 'operating_pressure', label: 'Rear operating (tested) pressure (blank: not known)', u: ['bar', 'psi'], pre: 'po_r', zeroBlank: true },
  { id: 'tyre_contact', box: 'tyre', sec: 'tractor', key: 'tyre_contact', label: 'Tyre contact', select: [], pre: 'tyre_contact',
    help: 'How the tyre footprint changes when the inflation differs from the tested pressure: Keller (2005), measured footprints (the default, checked against field tests), or the older flat footprint of Wong (doc/model.md \u00a711).' },
  { id: 'ci', box: 'soil', key: 'CI', label: 'Cone index, penetrometer (empirical tyre models only; blank: preset)', u: ['kPa', 'psi'] },
  { id: 'pull', box: 'job', job: 'pull', key: 'pull', label: 'Drawbar pull', u: ['kN', 'lbf'], def: 27.5e3 },
  { id: 'imp_width', box: 'job', job: 'imp', key: 'width', label: 'Working width (or number of tools)', u: ['m', 'in'] },
  { id: 'imp_depth', box: 'job', job: 'imp', key: 'depth', label: 'Working depth', u: ['cm', 'in'] },
  { id: 'speed', box: 'job', job: 'imp', key: 'speed', label: 'Travel speed', u: ['km/h', 'mph'], def: 7 / 3.6 },
  { id: 'front_carrier', box: 'ballast', sec: 'ballast', key: 'front_carrier', label: 'Front weight carrier ahead of front axle', u: ['m', 'in'], def: 1.0 },
  { id: 'rear_ballast', box: 'ballast', sec: 'ballast', key: 'rear_ballast', label: 'Rear ballast behind rear axle', u: ['m', 'in'], def: 0 },
  { id: 'max_mass', box: 'ballast', sec: 'ballast', key: 'max_mass', label: 'Total mass cap (blank: none)', u: ['kg', 'lb'] },
  { id: 'min_front_share', box: 'ballast', sec: 'ballast', key: 'min_front_share', label: 'Least front share (steering)', u: ['%', '%'], def: 0.2 },
  { id: 'table_f', box: 'ballast', sec: 'ballast', key: 'tyre_table_front', label: 'Front tyre load table, one tyre (pressure:load, ...)', u: ['', ''], text: true, ph: '0.8bar:3150kg, 1.6bar:4500kg' },
  { id: 'table_r', box: 'ballast', sec: 'ballast', key: 'tyre_table_rear', label: 'Rear tyre load table, one tyre (pressure:load, ...)', u: ['', ''], text: true, ph: '0.8bar:4000kg, 1.6bar:5600kg' },
  { id: 'max_sigma', box: 'ballast', sec: 'ballast', key: 'max_subsoil_stress', label: 'Subsoil stress limit at 0.5 m (20 in) depth (blank: none)', u: ['kPa', 'psi'],
    help: 'The soil strength (precompression stress), e.g. 80 kPa: the advice keeps the stress at 0.5 m within it, and the compaction risk per depth is stress / strength.' },
  { id: 'fuel_width', box: 'ballast', key: 'working_width', label: 'Working width, for the fuel per hectare (blank: none)', u: ['m', 'ft'] },
  { id: 'fuel_speed', box: 'ballast', key: 'fuel_speed', label: 'Travel speed for the fuel (blank: fastest gear at full throttle)', u: ['km/h', 'mph'] },
  // the soil the strength of the compaction risk is estimated from (dbw_update's texture, bulk_density, water_content)
  { id: 'texture', box: 'strength', key: 'texture', label: 'Soil texture', select: [], def: 'medium',
    help: 'The texture class of the European (FAO) classification, from the clay (finer than 2 \u00b5m) and sand (coarser than 50 \u00b5m) content of the soil.' },
  { id: 'bulk_density', box: 'strength', key: 'bulk_density', label: 'Dry bulk density', u: ['g/cm3', 'g/cm3'], def: 1400,
    help: 'The dry soil\u2019s mass per volume: typically 1.2 (freshly tilled) to 1.6 g/cm3 (compacted), about 1.4 g/cm3 in an arable topsoil.' },
  { id: 'water_content', box: 'strength', key: 'water_content', label: 'Water content', u: ['%', '%'], def: 0.18,
    help: 'Gravimetric: the mass of water per mass of dry soil, e.g. 10 % (dry) to 30 % (wet) in a loam.' },
  // a topsoil and a subsoil (dbw_update's layered, top_depth, sub_*): the library's horizons
  { id: 'top_depth', box: 'layers', key: 'bottom', label: 'Topsoil down to', u: ['m', 'in'], def: 0.3,
    help: 'The depth of the topsoil’s lower boundary (the plough layer: typically 0.25 to 0.35 m); a depth on it counts as topsoil.' },
  { id: 'sub_given', box: 'subgiven', key: 'sigma_pc', label: 'Subsoil strength', u: ['kPa', 'psi'] },
  { id: 'sub_texture', box: 'subsoil', key: 'texture', label: 'Subsoil texture', select: [], def: 'medium' },
  { id: 'sub_bulk_density', box: 'subsoil', key: 'bulk_density', label: 'Subsoil dry bulk density', u: ['g/cm3', 'g/cm3'], def: 1500 },
  { id: 'sub_water_content', box: 'subsoil', key: 'water_content', label: 'Subsoil water content', u: ['%', '%'], def: 0.2 },
];
/* the library's keys of a horizon's error (dbw_update's strength_error,
 * strength_horizon 0 topsoil, 1 subsoil) to fields; a topsoil given is
 * typed beside the table into the limit's field */
const HORIZON_KEYS = [{ bottom: 'top_depth', sigma_pc: 'max_sigma', texture: 'texture', bulk_density: 'bulk_density', water_content: 'water_content' },
  { bottom: 'top_depth', sigma_pc: 'sub_given', texture: 'sub_texture', bulk_density: 'sub_bulk_density', water_content: 'sub_water_content' }];
/* library keys (of errors) to fields */
const KEYMAP = { W: 'mass', mass: 'mass', K_M: 'front_share', front_axle_share: 'front_share',
  B: 'B', h: 'h', L: 'L', lead: 'L', eta_tr: 'eta_tr', r_f: 'r_f', r_r: 'r_r', b_f: 'b_f', b_r: 'b_r',
  d_f: 'd_f', d_r: 'd_r', h_s_f: 'h_s_f', h_s_r: 'h_s_r',
  tyre_pressure_front: 'p_f', tyre_pressure_rear: 'p_r', drive: 'drive', wheel_model: 'wheel_model',
  CI: 'ci', F_DP: 'pull', pull: 'pull', width: 'imp_width', tools: 'imp_width', depth: 'imp_depth',
  speed: 'speed', front_carrier: 'front_carrier', rear_ballast: 'rear_ballast', max_mass: 'max_mass',
  min_front_share: 'min_front_share', tyre_table_front: 'table_f', tyre_table_rear: 'table_r',
  max_subsoil_stress: 'max_sigma', texture: 'texture', bulk_density: 'bulk_density', water_content: 'water_content', tyre_contact: 'tyre_contact', working_width: 'fuel_width', fuel_speed: 'fuel_speed' };
/* how the form shows the library's texture classes (drawbar_texture_eu_name) */
const TEXTURE_TEXT = { coarse: 'coarse \u2013 sandy (clay under 18 %, sand over 65 %)',
  medium: 'medium \u2013 loamy (clay under 35 %, sand 15 % or more)',
  'medium fine': 'medium fine \u2013 silty (clay under 35 %, sand under 15 %)',
  fine: 'fine \u2013 clayey (clay 35 to 60 %)', 'very fine': 'very fine \u2013 heavy clay (clay 60 % or more)' };
/* how the form shows the library's tyre contacts (drawbar_tyre_contact_name) */
const CONTACT_TEXT = { keller: 'Keller (2005), default', wong: 'Wong flat (former)' };
/* how the form shows the library's tyre models (drawbar_wheel_model_name) */
const MODEL_TEXT = { 'wong-reece': 'Wong-Reece (soil mechanics), default', brixius: 'Brixius (cone index)',
  'wismer-luth': 'Wismer-Luth (cone index)', zoz: 'Zoz (cone index)', schreiber: 'Schreiber (cone index)' };

let lib = null, presets = null, last = null, pending = false, trade = null, tradeKey = null;
/* the tractor preset whose engine and gearbox give the fuel: the one last
 * loaded (kept while its values are edited, as `drawbar ballast --tractor
 * NAME --set ...` keeps the preset's engine); '' after "(own values)" */
let engineOf = '';
const TRADE_N = 11;
const $ = (id) => document.getElementById(id);
const imperial = () => document.querySelector('input[name=units]:checked').value === 'imperial';
const unitOf = (f) => f.u ? f.u[imperial() ? 1 : 0] : '';
/* the soil strength of the compaction risk: given (the subsoil stress limit) or estimated from the soil */
const estimating = () => document.querySelector('input[name=strength]:checked').value === 'estimate';
/* a topsoil and a subsoil, the subsoil's strength estimated */
const layered = () => $('layered').checked;
const subEstimating = () => document.querySelector('input[name=sub_strength]:checked').value === 'estimate';
const STRENGTH_BOXES = ['strength', 'layers', 'subgiven', 'subsoil'];

/* a display number: up to 6 significant digits, no trailing zeros */
function fmt(v, digits = 6) {
  if (v === null || v === undefined || !isFinite(v)) return '';
  let s = Number(v).toPrecision(digits);
  if (s.includes('e')) return String(Number(s));
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  return s;
}

function buildForm() {
  for (const f of FIELDS) {
    const div = document.createElement('div');
    div.className = 'f';
    div.dataset.job = f.job || '';
    const lab = document.createElement('label');
    lab.htmlFor = f.id;
    lab.textContent = f.label;
    let el;
    if (f.select) {
      el = document.createElement('select');
      for (const [v, t] of f.select) el.add(new Option(t, v));
    } else {
      el = document.createElement('input');
      el.type = 'text';
      el.inputMode = f.text ? 'text' : 'decimal';
      if (f.ph) el.placeholder = f.ph;
    }
    el.id = f.id;
    el.name = f.id;
    const u = document.createElement('span');
    u.className = 'u';
    u.id = f.id + '-unit';
    const msg = document.createElement('span');
    msg.className = 'msg';
    msg.id = f.id + '-msg';
    msg.setAttribute('role', 'alert');
    el.setAttribute('aria-describedby', msg.id + ' ' + u.id + (f.help ? ' ' + f.id + '-help' : ''));
    div.append(lab, el, u, msg);
    if (f.help) {
      const help = document.createElement('span');
      help.className = 'help';
      help.id = f.id + '-help';
      help.textContent = f.help;
      div.append(help);
    }
    $(f.box + '-fields').append(div);
    el.addEventListener(f.select ? 'change' : 'input', () => {
      if (f.box === 'tractor' || f.box === 'tyre') $('preset').value = '';
      schedule();
    });
  }
}

/* set a field to an SI value, remembering it exactly while the shown text
 * is not edited (so that a preset gives the library its exact numbers) */
function setSI(f, v) {
  const el = $(f.id);
  if (f.select) { el.value = v; return; }
  if (v === undefined || v === null || (f.zeroBlank && v === 0)) {
    el.value = ''; delete el.dataset.si; return;
  }
  const x = v / SI[unitOf(f)], shown = f.u && f.u[0] === 'kg' ? String(Math.round(x)) : fmt(x, 4);
  el.value = shown;
  el.dataset.si = String(v);
  el.dataset.shown = shown;
}

function showUnits() {
  for (const f of FIELDS) if (f.u) $(f.id + '-unit').textContent = unitOf(f);
  $('strength_given-unit').textContent = unitOf(FIELDS.find((f) => f.id === 'max_sigma'));
}

/* the text the library reads for a field: the exact SI value of a preset,
 * or what was typed with the field's unit (unless it carries its own) */
function valueText(f) {
  const el = $(f.id);
  const t = el.value.trim().replace(/^(-?\d+),(\d+)(\s*[A-Za-z%/]*)$/, '$1.$2$3');
  if (f.select || f.text || t === '') return t;
  if (el.dataset.si !== undefined && t === el.dataset.shown) {
    const siUnit = { kg: 'kg', lb: 'kg', '%': '', m: 'm', in: 'm', cm: 'm', bar: 'Pa', psi: 'Pa',
      kN: 'N', lbf: 'N', kPa: 'Pa', 'km/h': 'm/s', mph: 'm/s', ft: 'm', 'g/cm3': 'kg/m3' }[unitOf(f)];
    return el.dataset.si + (siUnit ? ' ' + siUnit : '');
  }
  const q = /[A-Za-z%]$/.test(t) ? t : t + ' ' + unitOf(f);
  // feet, which the library does not read, into metres
  const ft = /^(\S+)\s*ft$/.exec(q);
  return ft && ft[1] !== '' && isFinite(Number(ft[1])) ? Number(ft[1]) * SI.ft + ' m' : q;
}

function loadPreset(name) {
  const p = presets.tractors.find((t) => t.name === name);
  engineOf = p ? p.name : '';
  if (!p) return;
  for (const f of FIELDS) if (f.pre) setSI(f, p[f.pre]);
  $('des_f').value = ''; $('des_r').value = '';
  if (p.soil) $('soil').value = p.soil;
}

/* the tractor file of the form; lines[i] = the field of line i + 1 */
function tractorFile() {
  const lines = [], fld = [];
  for (const sec of ['tractor', 'front_tyres', 'rear_tyres', 'ballast']) {
    lines.push('[' + sec + ']'); fld.push(null);
    for (const f of FIELDS) {
      if (f.sec !== sec) continue;
      // estimated, the soil's strength replaces the limit typed (dbw_update)
      // so does the strength at 0.5 m of a topsoil and a subsoil
      if (f.id === 'max_sigma' && (estimating() || layered())) continue;
      const v = valueText(f);
      if (v === '') continue;
      lines.push(f.key + ' = ' + v); fld.push(f.id);
    }
  }
  return { text: lines.join('\n') + '\n', fld };
}

function implementFile() {
  let t = DRAWBAR_IMPLEMENTS[$('job').value];
  const w = $('imp_width').value.trim(), d = $('imp_depth').value.trim();
  const wkey = /^tools\s*=/m.test(t) ? 'tools' : 'width';
  const wtext = wkey === 'tools' ? w : valueText(FIELDS.find((f) => f.id === 'imp_width'));
  if (w !== '') t = t.replace(new RegExp('^' + wkey + '\\s*=.*$', 'm'), wkey + ' = ' + wtext);
  if (d !== '') t = t.replace(/^depth\s*=.*$/m, 'depth = ' + valueText(FIELDS.find((f) => f.id === 'imp_depth')));
  return t;
}

function implementDefaults() {
  const t = DRAWBAR_IMPLEMENTS[$('job').value];
  if (!t) return;
  const tools = t.match(/^tools\s*=\s*(\S+)/m), width = t.match(/^width\s*=\s*(.+)$/m);
  const depth = t.match(/^depth\s*=\s*(.+)$/m);
  $('imp_width').value = tools ? tools[1] : width ? width[1].trim() : '';
  $('imp_width-unit').textContent = tools ? 'tools' : unitOf(FIELDS.find((f) => f.id === 'imp_width'));
  $('imp_depth').value = depth ? depth[1].trim() : '';
}

function clearMessages() {
  for (const f of FIELDS) {
    $(f.id + '-msg').textContent = '';
    $(f.id).removeAttribute('aria-invalid');
  }
  $('strength_given-msg').textContent = '';
  $('strength_given').removeAttribute('aria-invalid');
  $('status').textContent = '';
  $('status').className = '';
}

/* A library message as the form shows it beside field id: without the
 * tractor file's line and key (the field's label is beside it), a missing
 * value as a request for one, the valid range in the field's unit. */
const SI_OF = { kg: 'kg', lb: 'kg', '%': '', m: 'm', in: 'm', cm: 'm', ft: 'm', bar: 'Pa', psi: 'Pa', kPa: 'Pa', kN: 'N', lbf: 'N', 'km/h': 'm/s', mph: 'm/s', 'g/cm3': 'kg/m^3' };
function plainMessage(id, e) {
  const f = FIELDS.find((x) => x.id === id);
  let m = e.message.replace(/^(?:--set|[a-z_]+:\d+): /, '');
  if (e.key && m.startsWith(e.key + ': ')) m = m.slice(e.key.length + 2);
  if (!f || !f.u || f.text) return m;
  const u = unitOf(f);
  // a topsoil depth of 0: the library's horizon without a bottom (to any depth), then the subsoil below it
  if (id === 'top_depth' && /which has no bottom/.test(m)) return fmt(Number(e.value) / SI[u], 4) + ' ' + u + ' is not below the surface: give the topsoil’s lower boundary (' + m + ')';
  // a horizon's own wording: "(horizon 2's bottom, below horizon 1's)"
  if (id === 'top_depth' || id === 'sub_given') m = m.replace(/ \(the horizon's bottom below the surface; 0: none\)$/, '');
  if (/^(missing in |empty value)/.test(m)) return 'a value is needed here (in ' + u + ')';
  m = m.replace(/ is not a number \(expected [^)]*\)$/, ' is not a number: enter one in ' + u + ' (with a decimal point, e.g. 2.5)');
  m = m.replace(/ \(= [^)]*\)/, '');
  m = m.replace(/\(\|F_DP\| < 10 W = ([^,]+), W = ([^)]+)\)(.*) below W$/, '(at most $1, the tractor\u2019s weight being $2)$3 below the weight');
  const v = (x) => fmt(Number(x) / SI[u], 4) + (u === '%' ? ' %' : ' ' + u);
  // the value refused, "'1900' kg/m^3 is out of range", in the field's unit too
  m = m.replace(/^'([-+\d.e]+)'(?: ([A-Za-z]+(?:\/[A-Za-z]+\^?\d?)?))? is /, (all, x, unit) => (unit || '') === SI_OF[u] ? v(x) + ' is ' : all);
  return m.replace(/allowed ([[(])([-+\d.e]+), ([-+\d.e]+)([\])])(?: ([A-Za-z]+(?:\/[A-Za-z]+\^?\d?)?))?/, (all, a, lo, hi, b, unit) => {
    if ((unit || '') !== SI_OF[u]) return all;
    return 'allowed: ' + (a === '(' ? 'above ' : 'from ') + v(lo) + (b === ')' ? ' and below ' : ' and up to ') + v(hi);
  });
}

function fieldMessage(id, msg) {
  if (!id || !$(id)) return false;
  $(id + '-msg').textContent = msg;
  $(id).setAttribute('aria-invalid', 'true');
  return true;
}

function showError(e, tf) {
  let id = null;
  if (e.where === 'tractor' && e.line > 0 && tf.fld[e.line - 1]) id = tf.fld[e.line - 1];
  if (!id) id = KEYMAP[e.key] || KEYMAP[e.key && e.key.replace(/^(front|rear)\./, '')];
  if (!id && e.where === 'soil') id = 'ci';
  if (!id && e.where === 'pull') id = $('job').value === 'pull' ? 'pull' : 'speed';
  if (e.where === 'tractor' && ['r', 'b', 'd', 'h_s', 'pressure', 'designation'].includes(e.key)) {
    const sec = tf.text.split('\n').slice(0, e.line).reverse().find((l) => l.startsWith('['));
    const axle = sec === '[rear_tyres]' ? 'r' : 'f';
    id = { r: 'r_', b: 'b_', d: 'd_', h_s: 'h_s_', pressure: 'p_', designation: 'des_' }[e.key] + axle;
  }
  // the implement's draft is the pull: its field is hidden, the speed's shown
  if (id === 'pull' && $('job').value !== 'pull') id = 'speed';
  if (!fieldMessage(id, id ? plainMessage(id, e) : e.message)) {
    $('status').textContent = e.message;
    $('status').className = 'err';
  }
}

/* ---- the update ------------------------------------------------------- */

function schedule() {
  if (pending) return;
  pending = true;
  requestAnimationFrame(() => { pending = false; update(); });
}

function update() {
  const t0 = performance.now();
  const job = $('job').value;
  document.querySelectorAll('#job-fields .f').forEach((d) => {
    d.hidden = d.dataset.job !== (job === 'pull' ? 'pull' : 'imp');
  });
  clearMessages();
  const tf = tractorFile();
  const isImp = job !== 'pull';
  const ciField = FIELDS.find((f) => f.id === 'ci');
  const fv = (id) => valueText(FIELDS.find((f) => f.id === id));
  const args = [tf.text, $('soil').value, valueText(ciField),
    fv('pull'), isImp ? implementFile() : '', fv('speed')];
  // the soil's strength: given (the limit's field, typed in either place)
  // or estimated from the soil, then it is the limit too (dbw_update)
  // or a topsoil (so given or estimated) down to a depth on a subsoil of
  // its own strength, each depth against its horizon's (the library's)
  const est = estimating(), lay = layered(), subEst = subEstimating();
  const soilArgs = [est ? $('texture').value : '', fv('bulk_density'), fv('water_content'),
    lay ? 1 : 0, fv('top_depth'), fv('max_sigma'), subEst ? $('sub_texture').value : '', fv('sub_bulk_density'), fv('sub_water_content'), fv('sub_given')];
  $('strength-given-f').hidden = est;
  $('strength-fields').hidden = !est;
  $('layers-fields').hidden = !lay;
  $('top-head').hidden = !lay;
  $('subsoil-box').hidden = !lay;
  $('subgiven-fields').hidden = subEst;
  $('subsoil-fields').hidden = !subEst;
  $('strength_given-f-label').textContent = lay ? 'Topsoil strength' : 'Soil strength (blank: not known)';
  $('strength_given-help').textContent = lay ? 'The topsoil’s precompression stress, e.g. 40 kPa for a loosened plough layer.'
    : 'The same number as the subsoil stress limit in the ballast options: the advice keeps the stress at 0.5 m within it.';
  $('max_sigma').disabled = est || lay;
  $('max_sigma-help').textContent = lay ? 'Now the strength at 0.5 m of the topsoil and subsoil in the compaction section.'
    : est ? 'Now the soil strength estimated from the soil in the compaction section (shown there).' : FIELDS.find((f) => f.id === 'max_sigma').help;
  if (document.activeElement !== $('strength_given')) $('strength_given').value = $('max_sigma').value;
  const json = lib.update(...args, 51, engineOf, fv('fuel_width'), fv('fuel_speed'), ...soilArgs);
  const ta = performance.now();
  // the trade-off (TRADE_N options of each kind, as `drawbar ballast
  // --plot`): computed again only when the library's inputs change
  const key = JSON.stringify(args.concat(soilArgs));
  if (key !== tradeKey) { trade = JSON.parse(lib.tradeoff(...args, TRADE_N, ...soilArgs)); tradeKey = key; }
  const t1 = performance.now();
  const r = JSON.parse(json);
  r.tradeoff = trade;
  last = r;
  if (r.error) showError(r.error, tf);
  if (r.fuel_error) showError(r.fuel_error, tf);
  if (r.strength_error) {
    const id = HORIZON_KEYS[r.strength_horizon || 0][r.strength_error.key];
    if (!fieldMessage(id, plainMessage(id, r.strength_error))) showError(r.strength_error, tf);
  }
  // the soil strength given here is the limit's field: its message here too
  if ($('max_sigma-msg').textContent) fieldMessage('strength_given', $('max_sigma-msg').textContent);
  render(r);
  saveState();
  const t2 = performance.now();
  window.drawbarTiming = { library: t1 - t0, tradeoff: t1 - ta, total: t2 - t0 };
  window.drawbarUpdates = (window.drawbarUpdates || 0) + 1;
  $('timing').textContent = (t2 - t0).toFixed(1) + ' ms (library ' + (t1 - t0).toFixed(1) + ' ms)';
}

/* display units of the results */
const forceU = () => imperial() ? 'lbf' : 'kN';
const massU = () => imperial() ? 'lb' : 'kg';
const pressU = () => imperial() ? 'psi' : 'bar';
const F = (v) => fmt(v / SI[forceU()], 4) + ' ' + forceU();
const M = (v) => Math.round(v / SI[massU()]) + ' ' + massU();
const P = (v) => (v / SI[pressU()]).toFixed(imperial() ? 1 : 2) + ' ' + pressU();
const pct = (v) => isFinite(v) && v !== null ? (100 * v).toFixed(2) + ' %' : '–';
function cell(v, text, id) {
  return '<td' + (id ? ' id="' + id + '"' : '') + (v !== undefined && v !== null ? ' data-v="' + v + '"' : '') + '>' + text + '</td>';
}

/* the charts' widths, read once per update before the results are
 * written (a read after a write would lay the page out again) */
let chartWidths = {};

function render(r) {
  chartWidths = Object.fromEntries(['chart', 'profile', 'tradeoff'].map((id) => [id, $(id).clientWidth]));
  drawChart(r);
  renderPoint(r);
  renderBallast(r);
  renderPressure(r);
  renderStrength(r);
  renderCompaction(r);
  drawTradeoff(r);
}

function renderPoint(r) {
  const rows = [];
  const p = r.point;
  if (p && p.status === 0) {
    rows.push(['Drawbar pull', p.F_DP, F(p.F_DP), 'wp-F']);
    rows.push(['Front wheel slip', p.s_f, pct(p.s_f), 'wp-s_f']);
    rows.push(['Rear wheel slip', p.s_r, pct(p.s_r), 'wp-s_r']);
    rows.push(['Tractive efficiency η<sub>T</sub>', p.eta_T, pct(p.eta_T), 'wp-eta_T']);
    rows.push(['Slip efficiency η<sub>S</sub>', p.eta_S, pct(p.eta_S), 'wp-eta_S']);
    rows.push(['Motion efficiency η<sub>M</sub>', p.eta_M, pct(p.eta_M), 'wp-eta_M']);
    if (p.windup) rows.push(['Wind-up', null, 'power circulates between the axles (front wheels pushed, rear wheels slipping)', 'wp-windup']);
  } else if (p) {
    rows.push(['Working point', null, 'none: the pull of ' + F(r.F) + ' is above the traction limit (the tyres would spin)', 'wp-none']);
  }
  if (r.sweet) {
    rows.push(['Sweet spot: pull of the highest η<sub>T</sub>', r.sweet.F_DP, F(r.sweet.F_DP), 'sweet-F']);
    rows.push(['Sweet spot η<sub>T</sub>', r.sweet.eta_T, pct(r.sweet.eta_T), 'sweet-eta_T']);
  }
  if (r.traction_limit !== undefined) rows.push(['Traction limit: the largest pull the tyres can give', r.traction_limit, F(r.traction_limit), 'limit-F']);
  $('point').innerHTML = rows.map(([a, v, t, id]) => '<tr><th scope="row">' + a + '</th>' + cell(v, t, id) + '</tr>').join('');
  $('point-note').textContent = p && p.status === 0 ? 'Tractive efficiency: the share of the engine\u2019s power that reaches the drawbar, = transmission \u00d7 slip \u00d7 motion efficiency. ' +
    'Slip efficiency: the power not lost to wheel slip; motion efficiency: the power not lost to rolling resistance (the tyres sinking into the soil).' : '';
}

/* A subsoil stress (Pa) as text, '*' above the limit lim (Pa, 0: none). */
const S = (v, lim) => v === null || v === undefined ? '–'
  : (v / SI[imperial() ? 'psi' : 'kPa']).toFixed(1) + (imperial() ? ' psi' : ' kPa') + (lim > 0 && v > lim ? ' *' : '');

/* ---- the fuel per hectare of the options (drawbar_field_best_fuel) ---- */
const fuelAreaU = () => imperial() ? 'gal/ac' : 'L/ha';
const fuelRateU = () => imperial() ? 'gal/h' : 'L/h';
const speedU = () => imperial() ? 'mph' : 'km/h';
/* one option's fuel per area, 2 decimals as `drawbar ballast` prints it ('-': no gear) */
const fuelKnown = (f) => f && f.gear >= 0 && f.fuel_per_area !== null;
const FA = (f) => fuelKnown(f) ? (f.fuel_per_area / SI[fuelAreaU()]).toFixed(2) : '-';
function fuelCell(f, id) {
  return '<td id="' + id + '-fuel"' + (fuelKnown(f) ? ' data-v="' + f.fuel_per_area + '" data-gear="' + f.gear_name + '"' : '') + '>' + FA(f) + '</td>';
}
/* the gear, speed and fuel per hour of an option's fuel */
function gearText(what, f) {
  if (!f || f.gear < 0) return what + ': no gear can do the job (' + (f ? f.limit : '') + ')';
  return what + ' gear ' + f.gear_name + ', ' + (f.v / SI[speedU()]).toFixed(2) + ' ' + speedU() + ', ' +
    (f.fuel_volume_rate / SI[fuelRateU()]).toFixed(2) + ' ' + fuelRateU();
}
/* The line under the ballast table: how the fuel column is had, or how to get it. */
function fuelNote(r) {
  const fu = r.fuel;
  let s;
  if (r.fuel_error) s = 'Fuel: ' + r.fuel_error.message + '.';
  else if (fu.error) s = 'Fuel: ' + fu.error.message + '.';
  else if (!fu.have_engine) {
    const withEngine = presets.tractors.filter((t) => t.engine).map((t) => t.name).join(', ');
    const p = presets.tractors.find((t) => t.name === engineOf);
    s = 'Fuel: no L/ha: ' + (p && p.engine ? fu.no_engine : (p ? 'tractor preset \'' + p.name + '\' has no engine data' : 'no tractor preset loaded, so no engine and gearbox') +
      ': load a preset with an engine and gearbox (' + withEngine + ')') + '.';
  } else if (!fu.on) s = 'Fuel: no L/ha without a working width (give the working width in the ballast options).';
  else {
    const b = r.ballast, wu = imperial() ? 'ft' : 'm';
    const parts = [gearText('current', fu.current), gearText('optimum split', fu.optimum)];
    if (b.front.useful) parts.push(gearText('front ballast', fu.front));
    if (b.rear.useful) parts.push(gearText('rear ballast', fu.rear));
    s = 'Fuel ' + fuelAreaU() + ': in the gear with the least fuel per ' + (imperial() ? 'acre' : 'hectare') + ', ' +
      (fu.travel_speed ? 'at ' + (fu.v / SI[speedU()]).toFixed(2) + ' ' + speedU() : 'full throttle') + ', working width ' +
      (fu.width / SI[wu]).toFixed(2) + ' ' + wu + ' (the engine and gearbox of the ' + engineOf + ' preset): ' + parts.join('; ') + '.';
  }
  return '<p class="caveat" id="fuel-note">' + s + '</p>';
}

function ballastRow(label, mass, K_M, pt, status, id, sigma, lim, fuel) {
  const fs = (100 * (1 - K_M)).toFixed(1) + ' %';
  const tail = status === 0 ? cell(pt.s_f, pct(pt.s_f)) + cell(pt.s_r, pct(pt.s_r)) + cell(pt.eta_T, pct(pt.eta_T), id + '-eta_T')
    : '<td colspan="3">no steady pull: above the traction limit</td>';
  const st = cell(sigma[0], S(sigma[0], lim), id + '-sigma_f') + cell(sigma[1], S(sigma[1], lim), id + '-sigma_r');
  return '<tr><th scope="row">' + label + '</th>' + cell(mass, M(mass), id + '-mass') + '<td>' + fs + '</td>' + tail +
    (fuel !== undefined ? fuelCell(fuel, id) : '') + st + '</tr>';
}

function moveText(where, pos, mv, b, o) {
  let s = '<p><strong>' + where + '</strong> (' + pos + '): ';
  const fs = (100 * (1 - mv.K_M)).toFixed(1);
  // a move to the split's optimum that lowers eta_T: said first, not "add"
  // (or a change that the 2 decimals shown do not see)
  const dd = mv.point.status === 0 && b.current.status === 0 ? 100 * (mv.point.eta_T - b.current.eta_T) : 0;
  const loss = dd < 0 || (dd > 0 && dd < 0.005);
  const span = '<span id="adv-' + where.split(' ')[0].toLowerCase() + '" data-v="' + mv.mass + '">' + M(mv.mass) + '</span>';
  if (loss) s += '<span class="warn">' + (dd > -0.005 ? 'no gain' : 'not worth it') + ' at this pull</span>: ';
  if (mv.limited === 0) s += loss ? 'adding ' + span + ' would give the best weight split at the new mass (front share ' + fs + ' %), but:'
    : 'add ' + span + ': front share becomes ' + fs + ' %, the best weight split at the new mass.';
  else if (mv.limited === 1) s += 'the optimum needs more than the total mass cap of ' + M(o.max_mass) + ' allows; the best reachable split takes all of it, ' + M(mv.mass) + ' (front share ' + fs + ' %).';
  else if (mv.limited === 2) s += 'the steering limit (front share ≥ ' + (100 * o.min_front_share).toFixed(0) + ' %) caps the split: the best reachable is ' + M(mv.mass) + ' (front share ' + fs + ' %).';
  else if (mv.limited === 4) s += 'with more than ' + M(mv.mass) + ' here the tractor cannot hold this pull steadily (at any split): the best reachable split takes ' + M(mv.mass) + ' (front share ' + fs + ' %).';
  else s += '<span id="adv-' + where.split(' ')[0].toLowerCase() + '-rejected">the ballast for the best weight split, ' + M(mv.unconstrained_mass) + ', would exceed the subsoil stress limit of ' + S(o.max_subsoil_stress, 0) + '</span>: the most ballast within it is <span id="adv-' + where.split(' ')[0].toLowerCase() + '" data-v="' + mv.mass + '">' + M(mv.mass) + '</span> (front share ' + fs + ' %).';
  if (!mv.within_limit) s += ' No ballast here keeps the subsoil stress within ' + S(o.max_subsoil_stress, 0) + ' (the advice ignores the limit).';
  if (mv.point.status === 0 && b.current.status === 0) {
    const d = 100 * (mv.point.eta_T - b.current.eta_T);
    s += (loss && mv.limited === 0 ? ' tractive' : ' Tractive') + ' efficiency ' + pct(b.current.eta_T) + ' → ' + pct(mv.point.eta_T) + ' (' + (Math.abs(d) < 0.005 ? '\u00b10.00' : (d >= 0 ? '+' : '') + d.toFixed(2)) + ' points), rear slip ' + pct(b.current.s_r) + ' → ' + pct(mv.point.s_r) + '.';
    if (d <= -0.005) s += ' The extra weight costs more in rolling resistance than the better split gains.';
  }
  if (mv.best_status === 0 && Math.abs(mv.best_mass - mv.mass) > 0.5)
    s += ' Best along this path: ' + (mv.best_mass < 0.5 ? 'no ballast here' : M(mv.best_mass)) + ' (tractive efficiency ' + pct(mv.best_eta_T) + ').';
  return s + '</p>';
}

function renderBallast(r) {
  const el = $('ballast');
  if (r.ballast_status === undefined) { el.innerHTML = '<p class="caveat">No advice without a valid pull.</p>'; return; }
  if (r.ballast_status !== 0) {
    el.innerHTML = '<p id="ballast-none">' + (r.ballast_status === 3 ? 'No advice: the pull of ' + F(r.F) + ' is above the traction limit at every weight split.' : 'No advice: ' + (r.error ? r.error.message : 'status ' + r.ballast_status)) + '</p>';
    return;
  }
  const b = r.ballast, o = r.ballast_options;
  const mass0 = r.W / 9.80665, K0 = r.K_M;
  const lim = o.max_subsoil_stress || 0;
  // the fuel column when the engine and the width are known (an object
  // per row, {} for a row without a point: '-')
  const fu = r.fuel && r.fuel.on && !r.fuel.error && !r.fuel_error ? r.fuel : null;
  const fr = (k) => fu ? fu[k] || {} : undefined;
  let h = '<div class="scroll"><table><tr><th></th><th>total mass</th><th>front share</th><th>front slip</th><th>rear slip</th><th>η<sub>T</sub></th>' + (fu ? '<th id="b-fuel-head">fuel ' + fuelAreaU() + '</th>' : '') + '<th>subsoil stress, front</th><th>subsoil stress, rear</th></tr>';
  h += ballastRow('current', mass0, K0, b.current, b.current.status, 'b-current', b.current_sigma, lim, fr('current'));
  h += ballastRow('optimum split, same mass', mass0, b.K_M_opt, b.optimum, b.optimum.status, 'b-opt', b.optimum_sigma, lim, fr('optimum'));
  if (b.front.useful) h += ballastRow('front ballast +' + M(b.front.mass), mass0 + b.front.mass, b.front.K_M, b.front.point, b.front.point.status, 'b-front', b.front.sigma, lim, fr('front'));
  if (b.rear.useful) h += ballastRow('rear ballast +' + M(b.rear.mass), mass0 + b.rear.mass, b.rear.K_M, b.rear.point, b.rear.point.status, 'b-rear', b.rear.sigma, lim, fr('rear'));
  h += '</table></div><p class="caveat">η<sub>T</sub>: tractive efficiency. Subsoil stress: the vertical stress in the soil ' + Z(o.stress_depth) + ' ' + depthU() + ' below one wheel carrying its share of the weight standing still (footprint after Keller 2005, spread with depth after Söhne, concentration factor ' + o.concentration + ')' + (lim > 0 ? '; *: above the limit ' + S(lim, 0) : '') + '.</p>';
  if (r.fuel) h += fuelNote(r);
  if (1 - K0 < o.min_front_share) h += '<p>Note: the current front share ' + (100 * (1 - K0)).toFixed(1) + ' % is below the steering limit of ' + (100 * o.min_front_share).toFixed(0) + ' %.</p>';
  if (!b.front.useful && !b.rear.useful) h += '<p id="adv-none">The current split is the optimum: no ballast needed.</p>';
  if (b.front.useful) h += moveText('Front weight carrier', fmt(o.front_arm / SI[imperial() ? 'in' : 'm'], 3) + (imperial() ? ' in' : ' m') + ' ahead of the front axle', b.front, b, o);
  if (b.rear.useful) h += moveText('Rear ballast', o.rear_arm > 0 ? fmt(o.rear_arm / SI[imperial() ? 'in' : 'm'], 3) + (imperial() ? ' in' : ' m') + ' behind the rear axle' : 'at the rear axle', b.rear, b, o);
  el.innerHTML = h;
}

function renderPressure(r) {
  const el = $('pressure');
  if (r.pressure_range) {
    const q = r.pressure_range, ax = q.axle ? 'rear' : 'front';
    el.innerHTML = '<p id="pressure-msg">' + (q.from_table
      ? 'The ' + ax + ' tyre table: one tyre carries at most ' + M(q.load_max / 9.80665) + ' (at ' + P(q.p_table_max) + '), its static wheel load is ' + M(q.V0 / 9.80665) + ': the tyre is overloaded.'
      : 'The ' + ax + ' tyres\u2019 least pressure ' + P(q.p_min) + ' is above the maximum ' + P(q.p_max) + '.') + '</p>';
    fieldMessage(q.axle ? 'table_r' : 'table_f', el.textContent);
    return;
  }
  if ($('wheel_model').value !== 'wong-reece') {
    el.innerHTML = '<p>No advice with the ' + $('wheel_model').value + ' tyre model: the inflation pressure acts through the flexible tyre of the Wong-Reece wheel.</p>';
    return;
  }
  if (!r.pressure) {
    el.innerHTML = r.pressure_status === 3 ? '<p>No pressure in the allowed ranges lets the tyres hold this pull.</p>' : '<p class="caveat">No advice.</p>';
    return;
  }
  const pr = r.pressure;
  const lim = r.ballast_options ? r.ballast_options.max_subsoil_stress || 0 : 0;
  let h = '<div class="scroll"><table><tr><th></th><th>wheel load</th><th>allowed pressure</th><th>current</th><th>advised</th><th>critical</th><th>η<sub>T</sub> advised</th><th>subsoil stress, current</th><th>subsoil stress, advised</th></tr>';
  pr.axle.forEach((a, k) => {
    const n = k ? 'rear' : 'front';
    h += '<tr><th scope="row">' + n + ' tyres</th>' + cell(a.V0, M(a.V0 / 9.80665)) + '<td>' + P(a.p_min) + ' – ' + P(a.p_max) + '</td>' +
      '<td>' + (a.p_current > 0 ? P(a.p_current) : 'not given (tyre taken as stiff)') + '</td>' + cell(a.p_best, P(a.p_best), 'p-best-' + n) +
      cell(a.p_gcr, P(a.p_gcr)) + cell(a.alone.eta_T, a.alone.status === 0 ? pct(a.alone.eta_T) : '–', 'p-alone-' + n) +
      cell(a.sigma_current, S(a.sigma_current, lim)) + cell(a.sigma_best, S(a.sigma_best, lim), 'p-sigma-' + n) + '</tr>';
  });
  h += '</table></div><p class="caveat">Wheel load: one wheel\u2019s share of the weight. η<sub>T</sub> advised: the tractive efficiency with the advised pressure on that axle alone. Critical: the pressure above which the tyre no longer flattens on this soil but sinks like a steel wheel (Bekker\u2019s equation (1.50)); it deflects while the pressure on its footprint is below it (' +
    ($('tyre_contact').value === 'wong' ? 'for Wong\u2019s flat footprint the inflation + carcass pressure' : 'for Keller\u2019s footprint the mean pressure on it, often below the inflation pressure') + '). Subsoil stress as above.</p>';
  if (pr.limit_binds) h += '<p id="p-rejected">The best pressures for traction, ' + P(pr.axle[0].p_unconstrained) + ' front / ' + P(pr.axle[1].p_unconstrained) + ' rear (tractive efficiency ' + pct(pr.unconstrained.eta_T) + '), would exceed the subsoil stress limit: the advised pressures are the best within it.</p>';
  if (!pr.within_limit) h += '<p id="p-none-within">No allowed pressure keeps the subsoil stress within ' + S(lim, 0) + ' (the advice ignores the limit): lighten the wheels.</p>';
  const d = 100 * (pr.best.eta_T - pr.current.eta_T);
  h += pr.current.status === 0
    ? '<p>Both axles at the advised pressures: tractive efficiency ' + pct(pr.current.eta_T) + ' → <span id="p-both" data-v="' + pr.best.eta_T + '">' + pct(pr.best.eta_T) + '</span> (' + (d >= 0 ? '+' : '') + d.toFixed(2) + ' points), rear slip ' + pct(pr.current.s_r) + ' → ' + pct(pr.best.s_r) + '.</p>'
    : '<p>Both axles at the advised pressures: tractive efficiency <span id="p-both" data-v="' + pr.best.eta_T + '">' + pct(pr.best.eta_T) + '</span> (at the current pressures the tyres cannot hold this pull).</p>';
  const fu = r.fuel && r.fuel.on && !r.fuel.error && !r.fuel_error ? r.fuel : null;
  if (fu && fu.pressure) {
    const sp = (id, f) => '<span id="' + id + '"' + (fuelKnown(f) ? ' data-v="' + f.fuel_per_area + '" data-gear="' + f.gear_name + '"' : '') + '>' + FA(f) + ' ' + fuelAreaU() + '</span>';
    h += '<p id="p-fuel">Both axles at the advised pressures: fuel ' + sp('p-fuel-current', fu.current) + ' → ' + sp('p-fuel-best', fu.pressure) +
      ' (' + gearText('current', fu.current) + '; ' + gearText('advised', fu.pressure) + ').</p>';
  }
  pr.axle.forEach((a, k) => {
    const n = k ? 'rear' : 'front';
    if (!a.flexible) h += '<p class="caveat">The ' + n + ' tyres at the advised pressure are at or above the critical pressure on this soil: they sink like a stiff wheel, flattened only on their footprint.</p>';
    if (a.p_best <= a.p_min * (1 + 1e-9) && a.p_max > a.p_min) h += '<p class="caveat">The ' + n + ' tyres do best at their least allowed pressure: lower would not carry the wheel load.</p>';
  });
  const rule = !pr.axle[0].from_table + !pr.axle[1].from_table;
  if (rule) h += '<p class="caveat">' + (rule === 2 ? 'Ranges' : pr.axle[0].from_table ? 'Rear range' : 'Front range') +
    ' of the allowed pressures: assumed, as no tyre load table is given (the least pressure scaled from 1.6 bar with the wheel load, ETRTO-style: p_min = 1.6 bar (V0 / L_ref)^1.25 with L_ref = 1.5 \u00d7 the wheel load of the tractor as given; at most 2.4 bar). For real limits enter the tyre maker\u2019s load table in the ballast options.</p>';
  h += '<p class="caveat">Current: the inflation given, else the operating (tested) pressure. Caution: the tyre model is tuned at the operating pressure; against three published field tests it over-states the gain of a lower pressure (by 1 to 2 % of travel speed at the pull on a 165 \u2192 110 kPa step on tilled soil) and under-states the loss from 140 to 190 kPa on a disc harrow (by up to 1.5 points of work capacity; doc/model.md section 11).</p>';
  el.innerHTML = h;
}

/* ---- the compaction risk per depth (dbw_update's "compaction") ------- */

const AXLES = [['front', '#1f77b4'], ['rear', '#d62728']];
/* the profile's options as the page names them: current (dashed), the
 * advised pressures (solid), an advised ballast move (dotted) */
function profileOptions(r) {
  const c = r.compaction;
  return c ? c.options.map((o) => ({ o, id: o.name,
    what: o.name === 'current' ? 'current' : o.name === 'pressure' ? 'advised pressures' : o.name + ' ballast +' + M(o.mass),
    dash: o.name === 'current' ? '6 4' : o.name === 'pressure' ? '' : '2 3' })) : [];
}
const depthU = () => imperial() ? 'in' : 'm';
const Z = (z) => fmt(z / SI[depthU()], 3);
const over = (q) => q !== null && q > 1;

/* Under the soil strength's choice: the estimate and where it comes from,
 * or why there is none (r.strength from dbw_update's read_strength). */
const SOURCE = 'Saffih-Hdadi et al. (2009, Soil & Tillage Research 105, 96\u2013103)';
function renderStrength(r) {
  const el = $('strength-note'), st = r.strength;
  if (layered()) {
    if (r.strength_error) { el.innerHTML = 'No soil strength: correct the value marked in red.'; return; }
    if (!st || !st.horizons) { el.innerHTML = ''; return; }
    el.innerHTML = horizonsText(st.horizons, true) + '. The strength at ' + Z(r.ballast_options ? r.ballast_options.stress_depth : 0.5) + ' ' + depthU() +
      ', <strong id="strength-limit" data-v="' + st.sigma_pc + '">' + S(st.sigma_pc, 0) + '</strong>, is the subsoil stress limit of the ballast and tyre-pressure advice' +
      (st.horizons.some((h) => h.texture) ? '; estimates by the relation of ' + SOURCE + ' for surface layers (deeper, an assumption)' : '') + '.';
    return;
  }
  if (!estimating()) {
    el.textContent = '';
    return;
  }
  if (r.strength_error) { el.innerHTML = 'No estimate: correct the soil\u2019s value marked in red.'; return; }
  if (!st || st.source !== 'estimate') { el.innerHTML = ''; return; }
  el.innerHTML = 'Estimated soil strength <strong id="strength-value" data-v="' + st.sigma_pc + '">' + S(st.sigma_pc, 0) + '</strong> for a ' + st.texture +
    ' soil of ' + fmt(st.bulk_density / SI['g/cm3'], 4) + ' g/cm3 at ' + fmt(100 * st.water_content, 4) + ' % water, by the relation of ' + SOURCE +
    ' for surface layers (a topsoil relation: deeper, an assumption). It is the soil strength of the whole page: the strength of the risk per depth and, in place of the one in the ballast options, the subsoil stress limit of the ballast and tyre-pressure advice.';
}

/* The horizons in words: "topsoil 40.0 kPa down to 0.3 m, subsoil 96.5 kPa
 * below (estimated for a medium soil of 1.5 g/cm3 at 20 % water)". */
function horizonsText(hs, soil) {
  const names = hs.length === 2 ? ['topsoil', 'subsoil'] : hs.map((_, i) => 'horizon ' + (i + 1));
  return hs.map((h, i) => '<span class="nw" data-horizon="' + i + '" data-v="' + h.sigma_pc + '">' + names[i] + ' ' + S(h.sigma_pc, 0) +
    (h.bottom !== null ? ' down to ' + Z(h.bottom) + ' ' + depthU() : ' below') + '</span>' +
    (soil && h.texture ? ' (estimated for a ' + h.texture + ' soil of ' + fmt(h.bulk_density / SI['g/cm3'], 4) + ' g/cm3 at ' + fmt(100 * h.water_content, 4) + ' % water)' : '')).join(', ');
}
/* a topsoil and a subsoil of their own strength (r.compaction.horizons) */
const perHorizon = (c) => c && c.horizons && c.horizons.length > 1;

/* The table: a row per depth, for a front and a rear wheel each option's
 * stress (its inflation pressure in the head), above the soil's strength
 * marked. */
function renderCompaction(r) {
  const el = $('compaction'), c = r.compaction;
  if (!c) { el.innerHTML = '<p class="caveat" id="compaction-none">No profile: no advice at this pull.</p>'; $('profile').innerHTML = ''; $('profile-notes').innerHTML = ''; return; }
  const opts = profileOptions(r), su = imperial() ? 'psi' : 'kPa', lim = c.sigma_pc > 0 ? c.sigma_pc : 0;
  // the soil's strength per depth beside the depth, when it differs with depth
  const sCol = perHorizon(c);
  let h = '<div class="scroll"><table id="cp-table"><tr><th rowspan="2" scope="col">depth, ' + depthU() + '</th>' +
    (sCol ? '<th rowspan="2" scope="col">soil strength, ' + su + '</th>' : '') +
    AXLES.map(([a]) => '<th colspan="' + opts.length + '" scope="colgroup">below a ' + a + ' wheel, ' + su + '</th>').join('') + '</tr><tr>';
  for (const k of [0, 1]) for (const p of opts) {
    const ax = p.o.axle[k];
    h += '<th scope="col">' + p.what + (ax.p_i !== null ? '<br>' + P(ax.p_i) : '') + '</th>';
  }
  h += '</tr>';
  c.z.forEach((z, i) => {
    h += '<tr data-z="' + z + '"><th scope="row">' + Z(z) + '</th>' +
      (sCol ? '<td class="S" id="cp-strength-' + i + '"' + (c.strength[i] !== null ? ' data-v="' + c.strength[i] + '">' + (c.strength[i] / SI[su]).toFixed(1) : '>–') + '</td>' : '');
    for (const k of [0, 1]) for (const p of opts) {
      const ax = p.o.axle[k], v = ax.sigma[i], q = ax.ratio[i];
      h += '<td id="cp-' + p.id + '-' + AXLES[k][0] + '-' + i + '"' + (over(q) ? ' class="risk"' : '') + (v !== null ? ' data-v="' + v + '"' : '') +
        (q !== null ? ' data-ratio="' + q + '" title="stress / soil strength ' + q.toFixed(2) + '"' : '') + '>' +
        (v !== null ? (v / SI[su]).toFixed(1) + (over(q) ? ' *' : '') : '–') + '</td>';
    }
    h += '</tr>';
  });
  el.innerHTML = h + '</table></div>';
  drawProfile(r);
  $('profile-notes').innerHTML = compactionNotes(r, opts, lim);
}

/* Below the figure: where the stress is above the soil's strength, or how
 * to see it; what the numbers are. */
function compactionNotes(r, opts, lim) {
  const c = r.compaction, su = imperial() ? 'psi' : 'kPa';
  let h;
  if (lim > 0 || perHorizon(c)) {
    const parts = opts.map((p) => {
      const deep = AXLES.map(([a], k) => {
        const i = p.o.axle[k].ratio.map(over).lastIndexOf(true);
        return a + ' wheel ' + (i < 0 ? 'none' : Z(c.z[i]) + ' ' + depthU());
      });
      const none = p.o.axle.every((a) => !a.ratio.some(over));
      return '<li data-option="' + p.id + '">' + p.what + ': ' + (none ? 'no depth at risk' : deep.join(', ')) + '</li>';
    });
    const est = r.strength && r.strength.source === 'estimate';
    h = '<div id="cp-risk"><p>Compaction risk, the stress above the soil strength (precompression stress) ' +
      (perHorizon(c) ? 'of each depth’s layer, ' + horizonsText(c.horizons, false) + (c.horizons.some((x) => x.texture) ? ' <span id="cp-source">(estimates after ' + SOURCE + ', a relation for surface layers)</span>' : '')
        : 'of ' + S(lim, 0) + (est ? ' <span id="cp-source">(estimated for a ' + r.strength.texture + ' soil after ' + SOURCE + ', a relation for surface layers)</span>' : '')) +
      ' (* in the table, shaded in the figure), from ' + Z(c.z[0]) + ' ' + depthU() + ' down to:</p><ul>' + parts.join('') + '</ul></div>';
  } else if (layered()) {
    h = '<p id="cp-risk">No risk shown: correct the topsoil’s or subsoil’s value marked in red.</p>';
  } else if (estimating()) {
    h = '<p id="cp-risk">No risk shown: the soil strength could not be estimated from the soil\u2019s values (see the message beside them).</p>';
  } else {
    h = '<p id="cp-risk">Give the soil strength (precompression stress), e.g. 80 kPa, above the table (the same as the subsoil stress limit in the ballast options), or estimate it from the soil, to see the risk: a depth where the stress is above it is at risk of compaction.</p>';
  }
  return h + '<p class="caveat">Vertical stress below the centre of one wheel carrying its share of the weight standing still, at the inflation pressure shown (footprint after Keller 2005, spread with depth after Söhne, concentration factor ' + c.concentration + '; the pulling forces of the wheel left out); risk = stress / soil strength, above 1 at risk (doc/model.md (S.9)). The ' +
    Z(r.ballast_options.stress_depth) + ' ' + depthU() + ' row is the subsoil stress of the ballast and tyre-pressure tables.</p>';
}

/* The figure, as Terranimo draws it: stress on x, depth down on y, a curve
 * per axle and option, the soil's strength a vertical line with the
 * stresses beyond it shaded and the depths above it ringed. */
function drawProfile(r) {
  const el = $('profile'), c = r.compaction;
  if (!c) { el.innerHTML = ''; return; }
  const opts = profileOptions(r), su = SI[imperial() ? 'psi' : 'kPa'], du = SI[depthU()], lim = c.sigma_pc > 0 ? c.sigma_pc : 0;
  const all = opts.flatMap((p) => p.o.axle.flatMap((a) => a.sigma.filter((v) => v !== null)));
  if (!all.length) { el.innerHTML = '<p class="caveat">No stress: the tyres\u2019 footprint cannot be computed from these inputs.</p>'; return; }
  // the strength per depth: one value (a vertical line), or a step per horizon
  const steps = perHorizon(c) ? horizonSteps(c) : null;
  const smax = steps ? Math.max(...steps.map((q) => q[2])) : lim;
  const xr = 1.08 * Math.max(...all, smax) / su, xstep = niceStep(xr / 6), x1 = Math.ceil(xr / xstep) * xstep;
  const z0 = c.z[0] / du, z1 = c.z[c.z.length - 1] / du;
  const cf = chartFrame(el, 0, x1, z0, z1, (z1 - z0) / (c.z.length - 1), 'vertical stress, ' + (imperial() ? 'psi' : 'kPa'), 'depth, ' + depthU(),
    { down: true, aspect: 0.75, maxW: 520, ydigits: 3 });
  const X = (v) => cf.X(v / su), Y = (z) => cf.Y(z / du);
  let s = cf.s;
  if (steps) {
    // shaded right of the step line, the line down through the horizons
    for (const [za, zb, v] of steps) s += '<rect x="' + X(v) + '" y="' + Y(za) + '" width="' + Math.max(0, cf.W - cf.R - X(v)) + '" height="' + (Y(zb) - Y(za)) + '" fill="#fbe3e0"/>';
    const pts = steps.flatMap(([za, zb, v]) => [X(v).toFixed(1) + ',' + Y(za).toFixed(1), X(v).toFixed(1) + ',' + Y(zb).toFixed(1)]);
    s += '<polyline class="strength-steps" data-v="' + steps.map((q) => q[2]).join(' ') + '" data-z="' + steps.map((q) => q[1]).join(' ') + '" fill="none" stroke="#8b1a10" stroke-width="2" points="' + pts.join(' ') + '"/>';
    const v = steps[steps.length - 1][2], right = X(v) > cf.L + 0.6 * (cf.W - cf.L - cf.R);
    s += '<text x="' + (X(v) + (right ? -4 : 4)) + '" y="' + (cf.H - cf.B - 6) + '" text-anchor="' + (right ? 'end' : 'start') + '" fill="#8b1a10">soil strength per layer</text>';
  } else if (lim > 0) {
    s += '<rect x="' + X(lim) + '" y="' + cf.T + '" width="' + Math.max(0, cf.W - cf.R - X(lim)) + '" height="' + (cf.H - cf.B - cf.T) + '" fill="#fbe3e0"/>';
    s += '<line class="strength" data-v="' + lim + '" x1="' + X(lim) + '" x2="' + X(lim) + '" y1="' + cf.T + '" y2="' + (cf.H - cf.B) + '" stroke="#8b1a10" stroke-width="2"/>';
    const right = X(lim) > cf.L + 0.6 * (cf.W - cf.L - cf.R); // the label left of a line far right
    s += '<text x="' + (X(lim) + (right ? -4 : 4)) + '" y="' + (cf.H - cf.B - 6) + '" text-anchor="' + (right ? 'end' : 'start') + '" fill="#8b1a10">soil strength ' + S(lim, 0) + (r.strength && r.strength.source === 'estimate' ? ' (estimated)' : '') + '</text>';
  }
  for (const p of opts) AXLES.forEach(([a, col], k) => {
    const ax = p.o.axle[k], pts = c.z.map((z, i) => [z, ax.sigma[i], ax.ratio[i]]).filter((q) => q[1] !== null);
    s += '<g class="profile" data-option="' + p.id + '" data-axle="' + a + '"><polyline fill="none" stroke="' + col + '" stroke-width="2"' + (p.dash ? ' stroke-dasharray="' + p.dash + '"' : '') +
      ' points="' + pts.map((q) => X(q[1]).toFixed(1) + ',' + Y(q[0]).toFixed(1)).join(' ') + '"/>';
    for (const [z, v, q] of pts) s += '<circle cx="' + X(v).toFixed(1) + '" cy="' + Y(z).toFixed(1) + '" r="' + (over(q) ? 4.5 : 2.5) + '" fill="' + col + '"' +
      (over(q) ? ' stroke="#8b1a10" stroke-width="2" class="risk"' : '') + '><title>' + a + ', ' + p.what + ', ' + Z(z) + ' ' + depthU() + ': ' + S(v, 0) + (q !== null ? ', stress / strength ' + q.toFixed(2) : '') + '</title></circle>';
    s += '</g>';
  });
  const key = (p) => p.dash === '' ? '<span class="k" style="background:#333"></span>' : '<span class="k ' + (p.dash === '6 4' ? 'D' : 'O') + '"></span>';
  const item = (k, t) => '<span class="nw">' + k + t + '</span>';
  const items = AXLES.map(([a, col]) => item('<span class="k" style="background:' + col + '"></span>', a + ' wheel')).concat(opts.map((p) => item(key(p), p.what)));
  if (lim > 0 || steps) items.push(item('<span class="k R"></span>', 'above the soil strength'), item('<span class="k X"></span>', 'at risk'));
  el.innerHTML = s + '</svg><p class="legend">' + items.join(' ') + '</p>';
}

/* The strength's steps within the figure's depths: [from, to (m), strength
 * Pa] per horizon that reaches into z[0] .. z[n-1] (c.horizons, the
 * library's). */
function horizonSteps(c) {
  const z0 = c.z[0], z1 = c.z[c.z.length - 1], out = [];
  let top = 0;
  for (const h of c.horizons) {
    const bottom = h.bottom === null ? Infinity : h.bottom;
    const a = Math.max(top, z0), b = Math.min(bottom, z1);
    if (b > a) out.push([a, b, h.sigma_pc]);
    top = bottom;
  }
  return out;
}

/* ---- the charts: inline SVG ------------------------------------------ */

/* The frame of a chart in el: x from x0 to x1 and y from y0 to y1 in
 * display units, a grid line and label every ystep of y, labels at a nice
 * step of x, the axes' titles (ytitle: text, or [text, shorter text for a
 * narrow chart]).  Returns the SVG so far and the scales. */
function chartFrame(el, x0, x1, y0, y1, ystep, xtitle, ytitle, opt = {}) {
  const W = Math.round(Math.min(opt.maxW || 640, Math.max(320, chartWidths[el.id] || el.clientWidth || 640))), H = Math.round(W * (opt.aspect || 0.53)), L = 48, R = 12, T = 14, B = 40;
  const X = (x) => L + (W - L - R) * (x - x0) / (x1 - x0);
  // opt.down: y grows downwards (a depth), y0 at the top
  const Y = (y) => { const f = (Math.min(Math.max(y, y0), y1) - y0) / (y1 - y0); return T + (H - T - B) * (opt.down ? f : 1 - f); };
  let s = '<svg viewBox="0 0 ' + W + ' ' + H + '" xmlns="http://www.w3.org/2000/svg">';
  for (let y = y0; y <= y1 + 1e-9 * ystep; y += ystep) {
    s += '<line x1="' + L + '" x2="' + (W - R) + '" y1="' + Y(y) + '" y2="' + Y(y) + '" stroke="#e3e3dc"/>';
    s += '<text x="' + (L - 6) + '" y="' + (Y(y) + 4) + '" text-anchor="end">' + fmt(y, opt.ydigits || 4) + '</text>';
  }
  const step = niceStep((x1 - x0) / 6);
  for (let x = x0; x <= x1 * 1.0001; x += step) s += '<text x="' + X(x) + '" y="' + (H - B + 16) + '" text-anchor="middle">' + fmt(x, 4) + '</text>';
  s += '<text x="' + ((W + L) / 2) + '" y="' + (H - 6) + '" text-anchor="middle">' + xtitle + '</text>';
  const yt = Array.isArray(ytitle) ? ytitle[W < 480 ? 1 : 0] : ytitle;
  s += '<text x="12" y="' + ((H - B) / 2) + '" transform="rotate(-90 12 ' + ((H - B) / 2) + ')" text-anchor="middle">' + yt + '</text>';
  return { s, X, Y, T, B, H, W, L, R };
}

function drawChart(r) {
  if (!r.curve) { $('chart').innerHTML = ''; return; }
  const fu = SI[forceU()];
  const c = chartFrame($('chart'), 0, r.traction_limit / fu, 0, 100, 20, 'drawbar pull, ' + forceU(), 'efficiency, %');
  const X = (F) => c.X(F / fu), Y = (e) => c.Y(100 * e);
  let s = c.s;
  const line = (col, idx) => '<polyline fill="none" stroke="' + col + '" stroke-width="2" points="' +
    r.curve.filter((p) => idx !== 2 || p[0] > 0).map((p) => X(p[0]).toFixed(1) + ',' + Y(p[idx]).toFixed(1)).join(' ') + '"/>';
  s += line('#1565c0', 2) + line('#c62828', 3) + line('#1b5e20', 1);
  s += '<line x1="' + X(r.traction_limit) + '" x2="' + X(r.traction_limit) + '" y1="' + c.T + '" y2="' + (c.H - c.B) + '" stroke="#555" stroke-dasharray="4 3"/>';
  s += '<text x="' + (X(r.traction_limit) - 4) + '" y="' + (c.T + 12) + '" text-anchor="end">traction limit</text>';
  if (r.point && r.point.status === 0) s += '<circle cx="' + X(r.point.F_DP) + '" cy="' + Y(r.point.eta_T) + '" r="5" fill="#000"><title>working point</title></circle>';
  s += '<rect x="' + (X(r.sweet.F_DP) - 8) + '" y="' + (Y(r.sweet.eta_T) - 8) + '" width="16" height="16" fill="none" stroke="#e7a800" stroke-width="3"><title>sweet spot</title></rect>';
  $('chart').innerHTML = s + '</svg>';
}

/* the trade-off's series (kind 0, 1, 2 of drawbar_ballast_tradeoff), as
 * the CLI's figure draws them */
const ETA_T = 'η<tspan baseline-shift="sub" font-size="9">T</tspan>';
const TRADE_SERIES = [['front ballast', '#1f77b4'], ['rear ballast', '#d62728'], ['tyre pressure, both axles', '#2ca02c']];
/* the larger of a [front, rear] pair of stresses (null when neither is known) */
const worst = (s) => s && (s[0] !== null || s[1] !== null) ? Math.max(s[0] ?? -Infinity, s[1] ?? -Infinity) : null;

/* The trade-off: eta_T against the subsoil stress below the more loaded
 * wheel over ballast and pressure (r.tradeoff from dbw_tradeoff), the
 * advised options circled, the stress limit dashed when one is given. */
function drawTradeoff(r) {
  const el = $('tradeoff'), t = r.tradeoff;
  const pts = t && t.points ? t.points.filter((p) => p.status === 0 && p.eta_T !== null && worst(p.sigma) !== null) : [];
  if (!t || t.error || !pts.length) {
    el.innerHTML = '<p class="caveat" id="tradeoff-none">No trade-off: ' + (!t || t.error ? 'correct the inputs marked in red first.' : 'no option can hold this pull.') + '</p>';
    return;
  }
  const su = SI[imperial() ? 'psi' : 'kPa'], lim = t.max_subsoil_stress > 0 ? t.max_subsoil_stress : 0;
  const marks = [];
  const b = r.ballast;
  if (b) for (const [k, mv] of [['front', b.front], ['rear', b.rear]]) {
    if (mv.useful && mv.point.status === 0) marks.push([k, worst(mv.sigma), mv.point.eta_T, k + ' ballast advised, ' + M(mv.mass)]);
  }
  if (r.pressure) marks.push(['pressure', worst([r.pressure.axle[0].sigma_best, r.pressure.axle[1].sigma_best]), r.pressure.best.eta_T,
    'pressures advised, ' + P(r.pressure.axle[0].p_best) + ' / ' + P(r.pressure.axle[1].p_best)]);
  const xs = pts.map((p) => worst(p.sigma) / su).concat(marks.map((m) => m[1] / su), lim / su);
  const ys = pts.map((p) => 100 * p.eta_T).concat(marks.map((m) => 100 * m[2]));
  const xr = 1.05 * Math.max(...xs), xstep = niceStep(xr / 6), x1 = Math.ceil(xr / xstep) * xstep;
  const y0 = Math.floor(Math.min(...ys) / 5) * 5 - 5, y1 = Math.ceil(Math.max(...ys) / 5) * 5 + 5;
  const c = chartFrame(el, 0, x1, y0, y1, niceStep((y1 - y0) / 5),
    'subsoil stress below the more loaded wheel, ' + (imperial() ? 'psi' : 'kPa'), ['tractive efficiency ' + ETA_T + ', %', ETA_T + ', %']);
  const X = (sigma) => c.X(sigma / su), Y = (e) => c.Y(100 * e);
  let s = c.s;
  if (lim > 0) {
    s += '<line class="limit" data-v="' + lim + '" x1="' + X(lim) + '" x2="' + X(lim) + '" y1="' + c.T + '" y2="' + (c.H - c.B) + '" stroke="#777" stroke-width="2" stroke-dasharray="6 4"/>';
    s += '<text x="' + (X(lim) - 4) + '" y="' + (c.T + 12) + '" text-anchor="end">limit</text>';
  }
  TRADE_SERIES.forEach(([name, col], k) => {
    const ps = pts.filter((p) => p.kind === k);
    if (!ps.length) return;
    s += '<g class="series" data-kind="' + k + '" data-name="' + name + '"><polyline fill="none" stroke="' + col + '" stroke-width="2" points="' +
      ps.map((p) => X(worst(p.sigma)).toFixed(1) + ',' + Y(p.eta_T).toFixed(1)).join(' ') + '"/>';
    for (const p of ps) {
      const what = k < 2 ? '+' + M(p.mass) : P(p.p[0]) + ' / ' + P(p.p[1]);
      s += '<circle cx="' + X(worst(p.sigma)).toFixed(1) + '" cy="' + Y(p.eta_T).toFixed(1) + '" r="3" fill="' + col + '" data-eta="' + p.eta_T +
        '" data-sigma-f="' + p.sigma[0] + '" data-sigma-r="' + p.sigma[1] + '" data-mass="' + p.mass + '" data-p-f="' + p.p[0] + '" data-p-r="' + p.p[1] +
        '"><title>' + name + ' ' + what + ': tractive efficiency ' + pct(p.eta_T) + ', subsoil stress ' + S(worst(p.sigma), 0) + '</title></circle>';
    }
    s += '</g>';
  });
  for (const [k, x, e, title] of marks) s += '<circle class="advised" data-mark="' + k + '" cx="' + X(x).toFixed(1) + '" cy="' + Y(e).toFixed(1) +
    '" r="8" fill="none" stroke="#000" stroke-width="2"><title>' + title + '</title></circle>';
  const n = (k) => t.points.filter((p) => p.kind === k);
  const mmax = n(0).length ? n(0)[n(0).length - 1].mass : 0;
  el.innerHTML = s + '</svg><p class="legend">' + TRADE_SERIES.map(([name, col]) => '<span class="nw"><span class="k" style="background:' + col + '"></span>' + name + '</span>').join(' ') +
    ' <span class="nw"><span class="k A"></span>advised</span>' + (lim > 0 ? ' <span class="nw"><span class="k L"></span>stress limit ' + S(lim, 0) + '</span>' : '') + '</p>' +
    '<p class="caveat" id="tradeoff-caption">Tractive efficiency η<sub>T</sub> at the pull of ' + F(t.F) + ' against the subsoil stress ' + Z(t.stress_depth) + ' ' + depthU() + ' below the more loaded wheel, for ballast from 0 to ' + M(mmax) +
    ' ahead or behind, and for both tyres from their least to their largest allowed pressure; options that cannot hold the pull left out. Up and to the left is better: more traction, less compaction.</p>';
}

function niceStep(x) {
  const p = Math.pow(10, Math.floor(Math.log10(x))), m = x / p;
  return p * (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10);
}

/* ---- state in the URL, CSV ------------------------------------------- */

function saveState() {
  const q = new URLSearchParams();
  q.set('units', imperial() ? 'imperial' : 'metric');
  q.set('engine', engineOf);
  for (const id of ['preset', 'soil', 'job']) q.set(id, $(id).value);
  q.set('strength', estimating() ? 'estimate' : 'given');
  q.set('layered', layered() ? '1' : '');
  q.set('sub_strength', subEstimating() ? 'estimate' : 'given');
  for (const f of FIELDS) {
    const el = $(f.id);
    if (el.dataset.si !== undefined && el.value.trim() === el.dataset.shown) q.set(f.id, '=' + el.dataset.si);
    else q.set(f.id, el.value);
  }
  history.replaceState(null, '', '#' + q.toString());
}

function loadState() {
  const q = new URLSearchParams(location.hash.slice(1));
  if (!q.has('preset')) return false;
  if (q.get('units') === 'imperial') document.querySelector('input[value=imperial]').checked = true;
  showUnits();
  for (const id of ['preset', 'soil', 'job']) if (q.has(id)) $(id).value = q.get(id);
  if (q.get('strength') === 'estimate') document.querySelector('input[name=strength][value=estimate]').checked = true;
  $('layered').checked = q.get('layered') === '1';
  if (q.get('sub_strength') === 'estimate') document.querySelector('input[name=sub_strength][value=estimate]').checked = true;
  engineOf = q.has('engine') ? q.get('engine') : $('preset').value;
  for (const f of FIELDS) {
    if (!q.has(f.id)) continue;
    const v = q.get(f.id);
    if (v.startsWith('=')) setSI(f, Number(v.slice(1)));
    else { $(f.id).value = v; delete $(f.id).dataset.si; }
  }
  return true;
}

function downloadCSV() {
  if (!last || !last.curve) return;
  const rows = ['F_DP_N,eta_T,eta_S,eta_M,s_f,s_r'].concat(last.curve.map((c) => c.join(',')));
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([rows.join('\n') + '\n'], { type: 'text/csv' }));
  a.download = 'drawbar-curve.csv';
  document.body.append(a);
  a.click();
  a.remove();
}

/* when the units change, show every untouched value in the new unit */
function switchUnits() {
  for (const f of FIELDS) {
    if (!f.u) continue;
    const el = $(f.id);
    const t = el.value.trim();
    let si = null;
    if (el.dataset.si !== undefined && t === el.dataset.shown) si = Number(el.dataset.si);
    else if (t !== '' && isFinite(Number(t))) si = Number(t) * SI[f.u[imperial() ? 0 : 1]];
    showUnits();
    if (si !== null && !(f.id === 'imp_width' && /^tools/m.test(DRAWBAR_IMPLEMENTS[$('job').value] || ''))) setSI(f, si);
  }
  if ($('job').value !== 'pull') implementDefaults();
  schedule();
}

DrawbarModule().then((m) => {
  const sig = ['string', 'string', 'string', 'string', 'string', 'string', 'number'];
  const soilSig = ['string', 'string', 'string', 'number', 'string', 'string', 'string', 'string', 'string', 'string'];
  lib = { update: m.cwrap('dbw_update', 'string', sig.concat(['string', 'string', 'string']).concat(soilSig)),
    tradeoff: m.cwrap('dbw_tradeoff', 'string', sig.concat(soilSig)) };
  presets = JSON.parse(m.ccall('dbw_presets', 'string', [], []));
  $('version').textContent = presets.version;
  FIELDS.find((f) => f.id === 'wheel_model').select = presets.wheel_models.map((w) => [w, MODEL_TEXT[w] || w]);
  FIELDS.find((f) => f.id === 'tyre_contact').select = presets.tyre_contacts.map((c) => [c, CONTACT_TEXT[c] || c]);
  for (const id of ['texture', 'sub_texture']) FIELDS.find((f) => f.id === id).select = presets.textures_eu.map((t) => [t, TEXTURE_TEXT[t] || t]);
  buildForm();
  const ps = $('preset');
  ps.add(new Option('(own values)', ''));
  for (const t of presets.tractors) ps.add(new Option(t.name + ' – ' + t.description, t.name));
  for (const s of presets.soils) $('soil').add(new Option(s.name + ' – ' + s.description, s.name));
  for (const k of Object.keys(DRAWBAR_IMPLEMENTS)) $('job').add(new Option('implement: ' + k.replace(/-/g, ' '), k));
  showUnits();
  for (const f of FIELDS) if (STRENGTH_BOXES.includes(f.box)) setSI(f, f.def);
  if (!loadState()) {
    ps.value = 'standard';
    for (const f of FIELDS) if (f.def !== undefined) setSI(f, f.def);
    loadPreset('standard');
  }
  ps.addEventListener('change', () => { loadPreset(ps.value); schedule(); });
  $('soil').addEventListener('change', schedule);
  $('job').addEventListener('change', () => { implementDefaults(); schedule(); });
  document.querySelectorAll('input[name=units]').forEach((r) => r.addEventListener('change', switchUnits));
  document.querySelectorAll('input[name=strength], input[name=sub_strength]').forEach((r) => r.addEventListener('change', schedule));
  $('layered').addEventListener('change', schedule);
  // the soil strength known: the subsoil stress limit's field, typed here
  $('strength_given').addEventListener('input', () => {
    $('max_sigma').value = $('strength_given').value;
    delete $('max_sigma').dataset.si;
    schedule();
  });
  $('csv').addEventListener('click', downloadCSV);
  window.addEventListener('resize', () => { chartWidths = {}; if (last) { drawChart(last); drawTradeoff(last); drawProfile(last); } });
  update();
  window.drawbarReady = true;
});
