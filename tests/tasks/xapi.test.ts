// The xAPI statement of a check: what a host forwards to its LRS.
import { describe, expect, it } from 'vitest';
import { buildXapiStatement, checkTask, XAPI_EXTENSIONS } from '../../src/tasks';

describe('buildXapiStatement', () => {
  it('a solved task: verb completed, scaled score 1, success, the state as the response', () => {
    const result = checkTask('graze', 'ray-sphere', { v: [0, -2, 0] }, { attempt: 2, hintsShown: 1 });
    const st = buildXapiStatement(result, { prompt: 'Drag v until the ray just grazes the sphere.' });
    expect(st.verb).toEqual({ id: 'http://adlnet.gov/expapi/verbs/completed', display: { en: 'completed' } });
    expect(st.object).toEqual({
      objectType: 'Activity',
      id: 'urn:vector-lab:task:ray-sphere:graze',
      definition: {
        type: 'http://adlnet.gov/expapi/activities/cmi.interaction', interactionType: 'other',
        name: { en: 'ray-sphere: graze' }, description: { en: 'Drag v until the ray just grazes the sphere.' },
      },
    });
    expect(st.result.score).toEqual({ scaled: 1, raw: 1, min: 0, max: 1 });
    expect(st.result.success).toBe(true);
    expect(st.result.completion).toBe(true);
    expect(JSON.parse(st.result.response)).toEqual(result.state);
    expect(st.result.extensions).toEqual({
      [XAPI_EXTENSIONS.attempts]: 2, [XAPI_EXTENSIONS.hintsShown]: 1, [XAPI_EXTENSIONS.solutionShown]: false, [XAPI_EXTENSIONS.goals]: [true, true],
    });
    expect(st.context.contextActivities.parent).toEqual([{ objectType: 'Activity', id: 'urn:vector-lab:demo:ray-sphere' }]);
    expect('actor' in st || 'timestamp' in st).toBe(false);
    // Plain JSON: survives postMessage / fetch unchanged.
    expect(JSON.parse(JSON.stringify(st))).toEqual(st);
  });
  it('a wrong answer with checks left: answered, score 0, not yet complete; the last check: completed', () => {
    const wrong = checkTask('graze', 'ray-sphere', {});
    const st = buildXapiStatement(wrong);
    expect(st.verb.id).toBe('http://adlnet.gov/expapi/verbs/answered');
    expect(st.result).toMatchObject({ score: { scaled: 0, raw: 0 }, success: false, completion: false });
    const last = checkTask('graze', 'ray-sphere', {}, { attempt: 3 });
    expect(buildXapiStatement(last).verb.id).toBe('http://adlnet.gov/expapi/verbs/completed');
    expect(buildXapiStatement(last).result).toMatchObject({ success: false, completion: true });
  });
  it('the host\u2019s actor, activity IRI, timestamp, verb and language', () => {
    const actor = { objectType: 'Agent', mbox: 'mailto:student@example.org' };
    const st = buildXapiStatement(checkTask('graze', 'ray-sphere', {}), {
      actor, objectId: 'https://course.example.org/week3#graze', timestamp: '2026-01-05T10:00:00Z', verb: 'completed', language: 'de',
    });
    expect(st.actor).toEqual(actor);
    expect(st.object.id).toBe('https://course.example.org/week3#graze');
    expect(st.timestamp).toBe('2026-01-05T10:00:00Z');
    expect(st.verb.display).toEqual({ de: 'completed' });
    expect(st.object.definition.name).toEqual({ de: 'ray-sphere: graze' });
  });
});
