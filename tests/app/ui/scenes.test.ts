import { describe, expect, it } from 'vitest';
import { exampleScenes, problemLines } from '../../../src/app/ui/scenes.ts';

const text = (t: string) => () => Promise.resolve(t);

describe('exampleScenes', () => {
  it('lists default first, then by name, without the JSON Schema', async () => {
    const scenes = exampleScenes({
      '/scenes/wind-gust.json': text('w'),
      '/scenes/scene.schema.json': text('schema'),
      '/scenes/default.json': text('d'),
      '/scenes/formation.json': text('f'),
    });
    expect(scenes.map((s) => s.name)).toEqual(['default', 'formation', 'wind-gust']);
    expect(scenes[0]?.path).toBe('/scenes/default.json');
    expect(await scenes[2]?.load()).toBe('w');
  });
});

describe('problemLines', () => {
  it('writes <path>: <message>', () => {
    expect(
      problemLines([
        { path: '$.initial.drones[0].position.z', message: 'must be at least 0' },
        { path: '', message: 'invalid' },
      ]),
    ).toEqual(['$.initial.drones[0].position.z: must be at least 0', '$: invalid']);
  });
});
