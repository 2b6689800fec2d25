/** The lab page's entry: mounts one lab on #app and exposes it as `window.vectorLab`. */
import { demos, partTitles } from '../demos/registry';
import { createApi, type VectorLabApi } from './api';
import { Lab } from './lab';

declare global {
  interface Window {
    vectorLab: VectorLabApi;
  }
}

const root = document.getElementById('app') ?? document.body.appendChild(document.createElement('main'));
const lab = new Lab(root, { demos, partTitles });
window.vectorLab = createApi(lab);
lab.start();
