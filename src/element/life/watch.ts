// What one living face listens to on its page, and only while it lives or follows the pointer:
// whether it is on screen, whether the page is hidden, prefers-reduced-motion, the pointer.
export const reducedMotion = (): boolean =>
  typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;

/** What the watch says. */
export interface LifeWatchHooks {
  /** The face came on screen (true) or left it. */
  screen(on: boolean): void;
  /** The page was hidden or shown. */
  visibility(): void;
  /** prefers-reduced-motion changed. */
  motion(): void;
  /** The pointer moved to (x, y), client coordinates. */
  pointer(x: number, y: number): void;
}

export interface LifeWatch {
  /** Listens for life (on screen, visibility, reduced motion) and for the pointer, or stops. */
  set(life: boolean, pointer: boolean): void;
}

export function watchLife(box: Element, hooks: LifeWatchHooks): LifeWatch {
  let observer: IntersectionObserver | null = null;
  let motion: MediaQueryList | null = null;
  const onPointer = (e: PointerEvent): void => hooks.pointer(e.clientX, e.clientY);
  const onVisibility = (): void => hooks.visibility();
  const onMotion = (): void => hooks.motion();
  return {
    set(on, pointer) {
      if (on && !observer && typeof IntersectionObserver === 'function') {
        observer = new IntersectionObserver((entries) => hooks.screen(entries[entries.length - 1]!.isIntersecting));
        observer.observe(box);
      } else if (!on && observer) {
        observer.disconnect();
        observer = null;
      }
      if (on && !motion && typeof matchMedia === 'function') {
        motion = matchMedia('(prefers-reduced-motion: reduce)');
        motion.addEventListener('change', onMotion);
      } else if (!on && motion) {
        motion.removeEventListener('change', onMotion);
        motion = null;
      }
      if (typeof document === 'undefined') return;
      document[on ? 'addEventListener' : 'removeEventListener']('visibilitychange', onVisibility);
      document[pointer ? 'addEventListener' : 'removeEventListener']('pointermove', onPointer as EventListener);
    },
  };
}
