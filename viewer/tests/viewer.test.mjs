// The viewer in a real browser (headless Debian Chromium, playwright-core): pages of lintel view
// load with no console error and no network, layers hide, a click on a door names it and its
// state, two rooms clicked one after the other show the route of lintel route. A screenshot of
// each state goes to LINTEL_VIEW_OUT (build/viewer-tests) for whoever changes the viewer to look at.
//   LINTEL=build/lintel node --test viewer/tests/
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { launch, openPage } from './browser.mjs';
import { lintelRoute, makePages, outDir, source } from './fixtures.mjs';

let browser;
let pages;

before(async () => {
  pages = makePages();
  browser = await launch();
});
after(async () => { await browser?.close(); });

// Two animation frames: what a click or a toggle changed has been drawn (labels are hidden and
// shown when a frame is drawn; a loaded machine may draw late).
const settle = (page) => page.evaluate(() => new Promise((resolve) =>
  requestAnimationFrame(() => requestAnimationFrame(resolve))));
const shot = async (page, name) => {
  await settle(page);
  await page.screenshot({ path: join(outDir, `${name}.png`) });
};
const infoTitle = (page) => page.locator('#info-title').textContent();

async function clickNode(page, id) {
  await settle(page);
  const at = await page.evaluate((node) => window.lintelViewer.screenPositionOf(node), id);
  assert.ok(at, `no screen position for ${id}`);
  await page.mouse.click(at.x, at.y);
}

async function topDown(page) {
  await page.click('#view-top');
  await page.waitForFunction(() => window.lintelViewer.topDown());
  await settle(page);
}

// Keyframe cameras sit over the rooms; hidden, a click lands on the floor below them.
const hideKeyframes = (page) => page.click('label[for=layer-keyframes]');

// A page seen from above with its keyframe cameras hidden: where the clicks of these tests land.
async function openFromAbove(file) {
  const opened = await openPage(browser, file);
  await topDown(opened.page);
  await hideKeyframes(opened.page);
  return opened;
}

describe('the office map', () => {
  test('loads with no console errors and fetches nothing', async () => {
    const { page, errors } = await openPage(browser, pages.office);
    const requests = [];
    page.on('request', (r) => requests.push(r.url()));
    await page.reload();
    await page.waitForFunction(() => window.lintelViewer?.ready && window.lintelViewer.frames() > 0);
    assert.deepEqual(errors, []);
    assert.deepEqual(requests.filter((u) => !u.startsWith('file:') && !u.startsWith('data:')), []);
    assert.match(await page.locator('#counts').textContent(), /10 walls · 2 doors · 4 passages · 4 rooms · 1 floors/);
    assert.equal(await page.locator('.room-label').count(), 4);
    await shot(page, 'office-3d');
    await page.close();
  });

  test('hiding a layer removes its objects; showing it brings them back', async () => {
    const { page, errors } = await openFromAbove(pages.office);
    assert.equal(await page.evaluate(() => window.lintelViewer.visibleLayer('doors')), true);
    await page.click('label[for=layer-doors]');
    assert.equal(await page.evaluate(() => window.lintelViewer.visibleLayer('doors')), false);
    await clickNode(page, 'd2');  // what is left there: the passage the door was in
    assert.notEqual(await page.evaluate(() => window.lintelViewer.selected()), 'd2');
    await shot(page, 'office-doors-hidden');
    await page.click('label[for=layer-rooms]');
    await page.click('label[for=layer-labels]');
    assert.equal(await page.evaluate(() => window.lintelViewer.visibleLayer('rooms')), false);
    await settle(page);
    assert.equal(await page.locator('.room-label:visible').count(), 0);
    await page.click('label[for=layer-doors]');
    await clickNode(page, 'd2');
    assert.equal(await page.evaluate(() => window.lintelViewer.selected()), 'd2');
    assert.deepEqual(errors, []);
    await page.close();
  });

  test('clicking a door shows its id, its state and its relations', async () => {
    const { page, errors } = await openFromAbove(pages.office);
    for (const [door, state] of [['d2', 'closed'], ['d1', 'open']]) {
      await clickNode(page, door);
      assert.equal(await infoTitle(page), `${door} · door`);
      assert.equal(await page.locator('#info tr[data-key=state] td').textContent(), state);
      // Both doors are in w0 (door_in_wall): the relation names it, as a link.
      assert.equal(await page.locator('#info ul.relations a[data-id=w0]').count(), 1);
      await shot(page, `office-door-${door}`);
    }
    // A relation's other end is a link that selects it.
    await page.locator('#info ul.relations a[data-id=w0]').click();
    assert.equal(await page.evaluate(() => window.lintelViewer.selected()), 'w0');
    assert.equal(await infoTitle(page), 'w0 · wall');
    assert.deepEqual(errors, []);
    await page.close();
  });

  test('two rooms clicked one after the other show the route of lintel route', async () => {
    const { page, errors } = await openFromAbove(pages.office);
    await clickNode(page, 'r0');
    assert.equal(await infoTitle(page), 'r0 · room');
    await clickNode(page, 'r3');
    assert.equal(await page.evaluate(() => window.lintelViewer.routeShown()), 'r0>r3');
    const expected = lintelRoute(join(source, 'scene_graph.json'), 'r0', 'r3');
    assert.equal(await page.locator('#route-info .route-steps').textContent(), expected.join(' → '));
    await shot(page, 'office-route-r0-r3');
    // The closed door d2 blocks q1: a route never goes through it.
    assert.ok(!expected.includes('q1'));
    // A click on nothing clears the route.
    await page.mouse.click(300, 60);
    assert.equal(await page.evaluate(() => window.lintelViewer.routeShown()), null);
    assert.deepEqual(errors, []);
    await page.close();
  });

  test('relations are drawn on demand, and the top-down view toggles', async () => {
    const { page, errors } = await openPage(browser, pages.office);
    assert.equal(await page.evaluate(() => window.lintelViewer.relationShown('joins')), 0);
    await page.click('label[for=relation-joins]');
    // One line per joins edge whose both ends are drawn: 7 in the office.
    assert.equal(await page.evaluate(() => window.lintelViewer.relationShown('joins')), 7);
    await page.click('label[for=relation-observes]');
    await shot(page, 'office-relations');
    await topDown(page);
    await shot(page, 'office-top-down');
    await page.click('#view-3d');
    assert.equal(await page.evaluate(() => window.lintelViewer.topDown()), false);
    assert.match(await page.locator('#scale .text').textContent(), /^\d+(\.\d+)? c?m$/);
    assert.deepEqual(errors, []);
    await page.close();
  });
});

describe('a map with no doors', () => {
  test('loads and routes with no console errors', async () => {
    const { page, errors } = await openFromAbove(pages['no-doors']);
    assert.match(await page.locator('#counts').textContent(), /0 doors/);
    await clickNode(page, 'r0');
    await clickNode(page, 'r3');
    assert.equal(await page.evaluate(() => window.lintelViewer.routeShown()), 'r0>r3');
    await shot(page, 'no-doors');
    assert.deepEqual(errors, []);
    await page.close();
  });
});

describe('a map with two storeys', () => {
  test('stacks the storeys and routes on the upper one', async () => {
    const { page, errors } = await openPage(browser, pages['two-storeys']);
    assert.match(await page.locator('#counts').textContent(), /8 rooms · 2 floors/);
    const heights = await page.evaluate(() => {
      const rooms = window.lintelViewer.viewer.data.rooms;
      return Object.fromEntries(rooms.map((r) => [r.id, r.outline[0][2]]));
    });
    assert.ok(Math.abs(heights.r104 - heights.r0 - 3) < 0.01, JSON.stringify(heights));
    await shot(page, 'two-storeys-3d');
    await topDown(page);
    await hideKeyframes(page);
    await clickNode(page, 'r104');
    await clickNode(page, 'r107');
    assert.equal(await page.evaluate(() => window.lintelViewer.routeShown()), 'r104>r107');
    // Drawn 0.3 m over the upper floor.
    const z = await page.evaluate(() => window.lintelViewer.viewer.data.routes['r104>r107'].path[0][2]);
    assert.ok(Math.abs(z - heights.r104 - 0.3) < 0.01, `route at ${z}`);
    await shot(page, 'two-storeys-route');
    // From above the upper storey hides the lower one; hiding it, a click reaches a lower room.
    await page.mouse.click(300, 60);
    await clickNode(page, 'r0');
    assert.equal(await page.evaluate(() => window.lintelViewer.selected()), 'r104');
    await page.click('label[for=storey-f101]');
    assert.equal(await page.evaluate(() => window.lintelViewer.storeyShown('f101')), false);
    await clickNode(page, 'r0');
    assert.equal(await page.evaluate(() => window.lintelViewer.selected()), 'r0');
    await shot(page, 'two-storeys-lower');
    assert.deepEqual(errors, []);
    await page.close();
  });
});
